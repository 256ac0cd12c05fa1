<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="move_to_row">
      <input_port name="row" type="int"/>
    </Action>
    <Action ID="thermal_scan">
      <input_port name="row" type="int"/>
    </Action>
    <Condition ID="temperature_high">
      <input_port name="row" type="int"/>
      <input_port name="threshold_c" type="double"/>
    </Condition>
    <Action ID="open_ticket">
      <input_port name="row" type="int"/>
      <input_port name="priority" type="int"/>
    </Action>
    <Action ID="return_to_dock"/>
    <Action ID="read_rack_label">
      <input_port name="row" type="int"/>
      <output_port name="label" type="std::string"/>
    </Action>
    <Action ID="reboot_server">
      <input_port name="hostname" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
