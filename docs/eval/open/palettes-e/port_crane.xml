<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveSpreader"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Action ID="EngageTwistlocks"/>
  <Condition ID="TwistlocksLocked"/>
  <Action ID="HoistContainer"><input_port name="height_m" type="double"/></Action>
  <Action ID="LowerContainer"><input_port name="height_m" type="double"/></Action>
  <Action ID="ReleaseTwistlocks"/>
</TreeNodesModel></root>
