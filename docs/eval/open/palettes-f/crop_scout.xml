<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="DriveTo">
      <input_port name="x" type="double"/>
      <input_port name="y" type="double"/>
    </Action>
    <Action ID="CaptureImage">
      <input_port name="band" type="std::string"/>
    </Action>
    <Condition ID="WeedDetected"/>
    <Action ID="SprayHerbicide">
      <input_port name="ml" type="double"/>
    </Action>
    <Action ID="TakeSoilSample">
      <input_port name="depth_cm" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
