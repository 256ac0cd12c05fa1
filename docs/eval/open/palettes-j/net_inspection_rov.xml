<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="dive_to_depth"><input_port name="depth_m" type="double"/></Action>
  <Action ID="inspect_net_segment"><input_port name="pen" type="std::string"/><input_port name="segment" type="int"/></Action>
  <Condition ID="hole_detected"><input_port name="segment" type="int"/></Condition>
  <Action ID="patch_hole"><input_port name="segment" type="int"/></Action>
  <Action ID="log_hole"><input_port name="pen" type="std::string"/><input_port name="segment" type="int"/></Action>
  <Action ID="surface"><input_port name="ascent_speed" type="double"/></Action>
  <Action ID="check_fish_behavior"><input_port name="pen" type="std::string"/></Action>
  <Action ID="clean_net_segment"><input_port name="segment" type="int"/></Action>
</TreeNodesModel></root>
