<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PickPanel">
      <input_port name="rack_slot" type="int"/>
    </Action>
    <Action ID="MoveToMount">
      <input_port name="row" type="int"/>
      <input_port name="column" type="int"/>
    </Action>
    <Action ID="AlignPanel">
      <input_port name="tolerance_mm" type="double"/>
    </Action>
    <Action ID="FastenBolts">
      <input_port name="torque_nm" type="double"/>
      <input_port name="count" type="int"/>
    </Action>
    <Action ID="CleanPanel"/>
    <Action ID="InspectWiring">
      <input_port name="string_id" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
