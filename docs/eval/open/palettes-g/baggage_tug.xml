<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="HitchCarts">
      <input_port name="count" type="int"/>
    </Action>
    <Action ID="DriveToStand">
      <input_port name="stand" type="std::string"/>
      <input_port name="max_speed_kmh" type="double"/>
    </Action>
    <Condition ID="CargoDoorOpen">
      <input_port name="stand" type="std::string"/>
    </Condition>
    <Action ID="UnloadToBelt">
      <input_port name="belt" type="int"/>
    </Action>
    <Action ID="RadioDispatch">
      <input_port name="message" type="std::string"/>
    </Action>
    <Action ID="CheckTirePressure"/>
    <Action ID="ChargeBattery">
      <input_port name="target_percent" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
