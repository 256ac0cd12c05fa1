<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="ConveyorGapAhead"/>
  <Action ID="PlacePlate"><input_port name="dish" type="std::string"/></Action>
  <Action ID="WaitSeconds"><input_port name="seconds" type="double"/></Action>
  <Action ID="RefillRice"/>
</TreeNodesModel></root>
