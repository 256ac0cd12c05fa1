<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="ComputePathToPose"><input_port name="goal" type="std::string"/></Action>
  <Action ID="FollowPath"/>
  <Action ID="ClearCostmap"/>
  <Action ID="Spin"><input_port name="angle" type="double"/></Action>
  <Action ID="BackUp"><input_port name="distance" type="double"/></Action>
</TreeNodesModel></root>
