<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="PickItem"/>
  <Condition ID="IsPlastic"/>
  <Condition ID="IsPaper"/>
  <Action ID="DropInBin"><input_port name="bin" type="std::string"/></Action>
</TreeNodesModel></root>
