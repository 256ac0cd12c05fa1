<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="Takeoff"><input_port name="altitude_m" type="double"/></Action>
  <Action ID="FlyToWaypoint"><input_port name="lat" type="double"/><input_port name="lon" type="double"/><input_port name="alt_m" type="double"/></Action>
  <Action ID="HoverFor"><input_port name="seconds" type="double"/></Action>
  <Action ID="CaptureImage"><input_port name="gimbal_pitch_deg" type="double"/><output_port name="image_path" type="std::string"/></Action>
  <Action ID="UploadImage"><input_port name="path" type="std::string"/></Action>
  <Condition ID="IsBatteryAbove"><input_port name="percent" type="int"/></Condition>
  <Action ID="ReturnToLaunch"/>
  <Action ID="Land"><input_port name="precision" type="bool"/></Action>
  <Action ID="ZoomCamera"><input_port name="level" type="int"/></Action>
  <Condition ID="IsWindTooStrong"><input_port name="limit_mps" type="double"/></Condition>
</TreeNodesModel></root>
