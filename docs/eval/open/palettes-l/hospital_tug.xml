<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="NavigateToStation"><input_port name="station" type="std::string"/></Action>
  <Action ID="CallElevator"><input_port name="floor" type="int"/></Action>
  <Condition ID="IsElevatorHere"><input_port name="floor" type="int"/></Condition>
  <Action ID="RideElevatorTo"><input_port name="floor" type="int"/></Action>
  <Action ID="WaitSeconds"><input_port name="seconds" type="int"/></Action>
  <Action ID="PlayChime"><input_port name="tune" type="std::string"/></Action>
  <Action ID="UnlockDrawer"><input_port name="drawer" type="int"/><input_port name="pin_required" type="bool"/></Action>
  <Action ID="WaitForConfirmation"><input_port name="timeout_s" type="int"/></Action>
  <Action ID="ReturnToBase"/>
  <Action ID="ReportBlockedPath"><input_port name="location" type="std::string"/></Action>
  <Action ID="ReadCartWeight"><output_port name="kg" type="double"/></Action>
</TreeNodesModel></root>
