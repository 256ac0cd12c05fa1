<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="GraspDish"><input_port name="dish" type="std::string"/></Action>
  <Condition ID="RackHasSpace"><input_port name="rack" type="std::string"/></Condition>
  <Action ID="PutInRack"><input_port name="rack" type="std::string"/></Action>
  <Action ID="CloseDishwasher"/>
</TreeNodesModel></root>
