<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="vision_locate_box"><output_port name="grasp_pose" type="std::string"/></Action>
  <Action ID="suction_pick"><input_port name="pose" type="std::string"/><input_port name="vacuum_kpa" type="double"/></Action>
  <Condition ID="check_vacuum"><input_port name="min_kpa" type="double"/></Condition>
  <Action ID="place_on_conveyor"><input_port name="conveyor" type="std::string"/></Action>
  <Action ID="release_suction"/>
  <Condition ID="is_pallet_empty"/>
  <Action ID="move_to_home"/>
  <Action ID="raise_alarm"><input_port name="code" type="int"/></Action>
  <Action ID="print_label"><input_port name="sku" type="std::string"/></Action>
  <Action ID="weigh_box"><output_port name="weight_kg" type="double"/></Action>
</TreeNodesModel></root>
