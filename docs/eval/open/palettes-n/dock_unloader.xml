<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="set_suction"><input_port name="kpa" type="double"/></Action>
  <Condition ID="is_trailer_empty"/>
  <Action ID="detect_next_box"><output_port name="box_pose" type="std::string"/></Action>
  <Action ID="pick_box"><input_port name="pose" type="std::string"/></Action>
  <Action ID="scan_label"><output_port name="destination" type="std::string"/></Action>
  <Condition ID="label_matches"><input_port name="label" type="std::string"/><input_port name="expected" type="std::string"/></Condition>
  <Action ID="place_on_pallet"><input_port name="pallet" type="std::string"/></Action>
  <Action ID="place_on_conveyor"><input_port name="lane" type="int"/></Action>
  <Action ID="request_human_help"><input_port name="reason" type="std::string"/></Action>
  <Action ID="open_dock_door"><input_port name="door" type="int"/></Action>
  <Action ID="log_count"/>
</TreeNodesModel></root>
