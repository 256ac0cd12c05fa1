<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="drive_to_site"><input_port name="site" type="std::string"/><input_port name="max_speed" type="double"/></Action>
  <Action ID="deploy_drill"/>
  <Action ID="drill_core"><input_port name="depth_cm" type="double"/><output_port name="core_id" type="std::string"/></Action>
  <Action ID="stow_arm"/>
  <Action ID="cache_sample"><input_port name="core_id" type="std::string"/><input_port name="tube" type="int"/></Action>
  <Condition ID="dust_storm_warning"/>
  <Action ID="send_telemetry"><input_port name="channel" type="std::string"/><input_port name="payload" type="std::string"/></Action>
  <Action ID="take_panorama"><input_port name="mast_azimuth_deg" type="double"/></Action>
  <Condition ID="sun_above_horizon"><input_port name="min_elevation_deg" type="double"/></Condition>
</TreeNodesModel></root>
