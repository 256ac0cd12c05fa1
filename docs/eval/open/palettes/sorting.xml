<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="PickNextItem"/>
  <Condition ID="IsColor"><input_port name="color" type="std::string"/></Condition>
  <Action ID="PlaceInBin"><input_port name="bin" type="std::string"/></Action>
</TreeNodesModel></root>
