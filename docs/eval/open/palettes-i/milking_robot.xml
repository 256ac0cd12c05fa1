<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="cleanTeats">
      <input_port name="stall" type="int"/>
    </Action>
    <Action ID="attachCups">
      <input_port name="stall" type="int"/>
    </Action>
    <Condition ID="milkQualityOk">
      <input_port name="stall" type="int"/>
    </Condition>
    <Action ID="startMilking">
      <input_port name="stall" type="int"/>
      <input_port name="tank" type="std::string"/>
    </Action>
    <Action ID="flagCow">
      <input_port name="stall" type="int"/>
    </Action>
    <Action ID="detachCups">
      <input_port name="stall" type="int"/>
    </Action>
    <Action ID="sprayDip">
      <input_port name="stall" type="int"/>
    </Action>
    <Action ID="feedConcentrate">
      <input_port name="stall" type="int"/>
      <input_port name="kg" type="double"/>
    </Action>
    <Action ID="openGate">
      <input_port name="gate" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
