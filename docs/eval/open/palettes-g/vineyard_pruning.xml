<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="drive_to_row">
      <input_port name="row" type="int"/>
    </Action>
    <Condition ID="vines_dormant">
      <input_port name="row" type="int"/>
    </Condition>
    <Action ID="find_next_cane"/>
    <Action ID="cut_cane">
      <input_port name="height_cm" type="double"/>
    </Action>
    <Action ID="tag_row">
      <input_port name="row" type="int"/>
    </Action>
    <Action ID="drive_to_shed"/>
    <Action ID="sharpen_blade"/>
    <Action ID="measure_sap_flow">
      <input_port name="row" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
