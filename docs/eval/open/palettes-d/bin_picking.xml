<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveToBin"><input_port name="bin" type="std::string"/></Action>
  <Action ID="PickItem"><input_port name="sku" type="std::string"/></Action>
  <Action ID="PlaceInTote"><input_port name="tote" type="int"/></Action>
  <Condition ID="ToteIsFull"><input_port name="tote" type="int"/></Condition>
</TreeNodesModel></root>
