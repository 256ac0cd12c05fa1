<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="NavigateTo"><input_port name="location" type="std::string"/></Action>
  <Action ID="ElevatorCall"><input_port name="floor" type="int"/></Action>
  <Condition ID="IsElevatorDoorOpen"/>
  <Action ID="ElevatorEnter"/>
  <Action ID="ElevatorSelectFloor"><input_port name="floor" type="int"/></Action>
  <Action ID="ElevatorExit"/>
  <Action ID="WaitSec"><input_port name="sec" type="int"/></Action>
  <Action ID="PlayAnnouncement"><input_port name="text" type="std::string"/></Action>
  <Action ID="UnlockDrawer"><input_port name="drawer" type="int"/><input_port name="badge_required" type="bool"/></Action>
  <Action ID="NotifyNurseStation"><input_port name="station" type="std::string"/><input_port name="message" type="std::string"/></Action>
  <Action ID="DockAndCharge"/>
  <Condition ID="IsBatteryLow"><input_port name="percent" type="int"/></Condition>
</TreeNodesModel></root>
