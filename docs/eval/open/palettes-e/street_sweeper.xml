<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="SweepSegment"><input_port name="street" type="std::string"/></Action>
  <Condition ID="HopperFull"/>
  <Action ID="DriveTo"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Action ID="EmptyHopper"/>
</TreeNodesModel></root>
