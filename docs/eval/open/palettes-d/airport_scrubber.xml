<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="NavigateToGate"><input_port name="gate" type="std::string"/></Action>
  <Action ID="ScrubFloorPass"><input_port name="width_m" type="double"/></Action>
  <Condition ID="FloorIsClean"/>
  <Action ID="EmptyDirtyWaterTank"/>
</TreeNodesModel></root>
