<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveToTank"><input_port name="tank" type="std::string"/></Action>
  <Condition ID="FishActive"><input_port name="tank" type="std::string"/></Condition>
  <Action ID="DispenseFood"><input_port name="tank" type="std::string"/><input_port name="grams" type="double"/></Action>
</TreeNodesModel></root>
