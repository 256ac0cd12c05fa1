<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="moveToPrinter">
      <input_port name="printer" type="std::string"/>
    </Action>
    <Condition ID="printFinished">
      <input_port name="printer" type="std::string"/>
    </Condition>
    <Condition ID="bedCooledBelow">
      <input_port name="printer" type="std::string"/>
      <input_port name="celsius" type="double"/>
    </Condition>
    <Action ID="removePart">
      <input_port name="printer" type="std::string"/>
    </Action>
    <Action ID="placeInBin">
      <input_port name="bin" type="std::string"/>
    </Action>
    <Action ID="flagPrinter">
      <input_port name="printer" type="std::string"/>
      <input_port name="status" type="std::string"/>
    </Action>
    <Action ID="homeArm"/>
    <Action ID="scrapeBed">
      <input_port name="printer" type="std::string"/>
    </Action>
    <Action ID="startNextJob">
      <input_port name="printer" type="std::string"/>
      <input_port name="gcode_file" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
