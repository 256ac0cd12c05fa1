<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="uav_arm"/>
  <Action ID="uav_takeoff"><input_port name="altitude_m" type="double"/></Action>
  <Action ID="uav_goto"><input_port name="lat" type="double"/><input_port name="lon" type="double"/><input_port name="alt_m" type="double"/></Action>
  <Action ID="uav_capture_photo"><input_port name="gimbal_pitch_deg" type="int"/></Action>
  <Condition ID="uav_battery_above"><input_port name="percent" type="int"/></Condition>
  <Action ID="uav_return_to_launch"/>
  <Action ID="uav_land"/>
  <Action ID="uav_set_speed"><input_port name="speed_mps" type="double"/></Action>
  <Action ID="uav_hover"><input_port name="seconds" type="int"/></Action>
</TreeNodesModel></root>
