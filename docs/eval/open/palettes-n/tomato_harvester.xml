<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="HRV_move_rail"><input_port name="position_m" type="double"/></Action>
  <Action ID="HRV_detect_ripe"><input_port name="min_ripeness" type="double"/><output_port name="fruit_id" type="std::string"/></Action>
  <Action ID="HRV_approach"><input_port name="fruit_id" type="std::string"/></Action>
  <Action ID="HRV_cut_stem"><input_port name="fruit_id" type="std::string"/></Action>
  <Action ID="HRV_place_in_crate"><input_port name="crate" type="std::string"/></Action>
  <Condition ID="HRV_crate_full"><input_port name="crate" type="std::string"/></Condition>
  <Action ID="HRV_swap_crate"><input_port name="crate" type="std::string"/></Action>
  <Action ID="HRV_spray_water"><input_port name="seconds" type="int"/></Action>
  <Action ID="HRV_measure_co2"><output_port name="ppm" type="int"/></Action>
</TreeNodesModel></root>
