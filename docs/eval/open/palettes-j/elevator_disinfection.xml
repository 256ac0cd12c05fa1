<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="navigateToElevator"><input_port name="elevator" type="std::string"/></Action>
  <Condition ID="elevatorIsFree"><input_port name="elevator" type="std::string"/></Condition>
  <Action ID="waitSeconds"><input_port name="seconds" type="double"/></Action>
  <Action ID="sprayButtonPanel"><input_port name="elevator" type="std::string"/><input_port name="duration_s" type="double"/></Action>
  <Action ID="wipePanel"><input_port name="elevator" type="std::string"/></Action>
  <Action ID="reportFault"><input_port name="elevator" type="std::string"/><input_port name="message" type="std::string"/></Action>
  <Action ID="activateUvLamp"><input_port name="minutes" type="int"/></Action>
  <Action ID="announceMessage"><input_port name="text" type="std::string"/></Action>
</TreeNodesModel></root>
