<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="LiftCar"><input_port name="plate" type="std::string"/></Action>
  <Condition ID="BayIsFree"><input_port name="bay" type="std::string"/></Condition>
  <Action ID="CarryToBay"><input_port name="bay" type="std::string"/></Action>
  <Action ID="LowerCar"/>
</TreeNodesModel></root>
