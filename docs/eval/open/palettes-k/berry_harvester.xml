<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="BaseMoveToRow"><input_port name="row_id" type="unsigned"/><input_port name="offset_m" type="double"/></Action>
  <Action ID="CameraDetectRipeBerry"><input_port name="min_ripeness" type="double"/><output_port name="target_pose" type="std::string"/></Action>
  <Action ID="ArmPickAt"><input_port name="pose" type="std::string"/><input_port name="grip_force_n" type="double"/></Action>
  <Action ID="ArmPlaceInTray"><input_port name="tray" type="std::string"/></Action>
  <Condition ID="IsTrayFull"><input_port name="tray" type="std::string"/></Condition>
  <Action ID="ArmMoveHome"/>
  <Action ID="BaseReturnToStation"/>
  <Action ID="SprayFungicide"><input_port name="dose_ml" type="double"/></Action>
</TreeNodesModel></root>
