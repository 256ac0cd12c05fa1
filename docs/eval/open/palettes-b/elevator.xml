<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="PressCallButton"/>
  <Condition ID="ElevatorDoorOpen"/>
  <Action ID="EnterCabin"/>
  <Action ID="SelectFloor"><input_port name="floor" type="int"/></Action>
  <Action ID="NotifyOperator"><input_port name="message" type="std::string"/></Action>
</TreeNodesModel></root>
