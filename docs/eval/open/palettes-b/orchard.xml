<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="ApproachTree"><input_port name="tree" type="std::string"/></Action>
  <Action ID="PickApple"/>
  <Action ID="DropInCrate"><input_port name="crate" type="std::string"/></Action>
</TreeNodesModel></root>
