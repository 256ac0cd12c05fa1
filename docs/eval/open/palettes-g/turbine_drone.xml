<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="TakeOff">
      <input_port name="altitude_m" type="double"/>
    </Action>
    <Action ID="FlyToBladeRoot">
      <input_port name="turbine" type="std::string"/>
      <input_port name="blade" type="std::string"/>
    </Action>
    <Action ID="RecordBladeSweep">
      <input_port name="blade" type="std::string"/>
      <input_port name="standoff_m" type="double"/>
    </Action>
    <Action ID="LandAtPad">
      <input_port name="pad" type="std::string"/>
    </Action>
    <Action ID="ReturnToHome"/>
    <Action ID="CheckWindSpeed">
      <input_port name="max_mps" type="double"/>
    </Action>
    <Action ID="SyncGimbal"/>
  </TreeNodesModel>
</root>
