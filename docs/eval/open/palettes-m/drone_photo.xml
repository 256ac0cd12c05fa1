<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="uav_gps_ok"><input_port name="min_satellites" type="int"/></Condition>
  <Action ID="uav_arm"/>
  <Action ID="uav_takeoff"><input_port name="altitude_m" type="double"/></Action>
  <Action ID="uav_fly_to"><input_port name="lat" type="double"/><input_port name="lon" type="double"/><input_port name="alt_m" type="double"/></Action>
  <Action ID="uav_take_photo"><input_port name="gimbal_pitch_deg" type="double"/><input_port name="burst" type="unsigned"/></Action>
  <Action ID="uav_return_to_launch"/>
  <Action ID="uav_land"/>
  <Action ID="uav_hover"><input_port name="seconds" type="unsigned"/></Action>
  <Action ID="uav_set_geofence"><input_port name="radius_m" type="double"/></Action>
</TreeNodesModel></root>
