<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="navigate_to_marker"><input_port name="marker_id" type="std::string"/></Action>
  <Action ID="level_scanner"/>
  <Action ID="run_lidar_scan"><input_port name="resolution_mm" type="double"/><output_port name="scan_file" type="std::string"/></Action>
  <Condition ID="check_scan_quality"><input_port name="scan_file" type="std::string"/><input_port name="min_points" type="unsigned"/></Condition>
  <Action ID="save_to_project"><input_port name="scan_file" type="std::string"/><input_port name="project" type="std::string"/></Action>
  <Action ID="measure_temperature"><output_port name="celsius" type="double"/></Action>
  <Action ID="mark_floor"><input_port name="color" type="std::string"/></Action>
</TreeNodesModel></root>
