<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="TakeOff"><input_port name="altitude_m" type="double"/></Action>
  <Action ID="FlyToBench"><input_port name="bench" type="int"/></Action>
  <Action ID="FindOpenFlower"/>
  <Action ID="HoverOverFlower"/>
  <Action ID="VibratePollinate"><input_port name="duration_s" type="double"/></Action>
  <Action ID="LandOnPad"/>
  <Condition ID="BatteryAbove"><input_port name="percent" type="int"/></Condition>
  <Action ID="SprayMist"><input_port name="ml" type="double"/></Action>
</TreeNodesModel></root>
