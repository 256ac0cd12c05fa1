<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="NavigateToRoom"><input_port name="room" type="std::string"/></Action>
  <Action ID="AnnounceArrival"><input_port name="message" type="std::string"/><input_port name="volume" type="int"/></Action>
  <Action ID="OpenDrawer"><input_port name="drawer_id" type="int"/></Action>
  <Action ID="WaitForBadgeScan"><input_port name="timeout_s" type="double"/><output_port name="staff_id" type="std::string"/></Action>
  <Action ID="CloseDrawer"><input_port name="drawer_id" type="int"/></Action>
  <Action ID="ReturnToDock"/>
  <Condition ID="IsBatteryLow"/>
  <Action ID="CallNurseStation"><input_port name="priority" type="int"/></Action>
</TreeNodesModel></root>
