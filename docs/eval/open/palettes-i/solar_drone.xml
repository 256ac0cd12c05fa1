<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="TakeOff">
      <input_port name="altitude" type="double"/>
    </Action>
    <Action ID="FlyNextLeg">
      <input_port name="spacing" type="double"/>
      <input_port name="speed" type="double"/>
    </Action>
    <Action ID="CaptureThermalImage">
      <input_port name="site" type="std::string"/>
    </Action>
    <Action ID="ReturnToLaunch"/>
    <Action ID="Land"/>
    <Condition ID="BatteryAbove">
      <input_port name="min_percent" type="int"/>
    </Condition>
    <Action ID="CleanLens"/>
  </TreeNodesModel>
</root>
