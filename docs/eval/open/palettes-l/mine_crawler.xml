<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DriveForward"><input_port name="distance_m" type="double"/><input_port name="speed_mps" type="double"/></Action>
  <Action ID="ScanRibs"><input_port name="resolution_cm" type="double"/></Action>
  <Condition ID="IsEndOfDrift"/>
  <Condition ID="IsMethaneBelow"><input_port name="limit_pct" type="double"/></Condition>
  <Action ID="UploadMap"><input_port name="channel" type="std::string"/></Action>
  <Action ID="ReturnToPortal"/>
  <Action ID="TakeThermalImage"><input_port name="label" type="std::string"/></Action>
  <Action ID="SoundHorn"><input_port name="duration_s" type="double"/></Action>
  <Action ID="DeployCommsRelay"/>
</TreeNodesModel></root>
