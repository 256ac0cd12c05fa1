<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="is_drone_landed"><input_port name="pad" type="int"/></Condition>
  <Action ID="bay_wait_ms"><input_port name="ms" type="int"/></Action>
  <Action ID="bay_open_hatch"/>
  <Action ID="bay_close_hatch"/>
  <Action ID="bay_center_drone"><input_port name="pad" type="int"/></Action>
  <Action ID="bay_extract_battery"><output_port name="pack_id" type="std::string"/></Action>
  <Action ID="bay_store_pack"><input_port name="pack_id" type="std::string"/><input_port name="charger_slot" type="int"/></Action>
  <Action ID="bay_fetch_charged_pack"><input_port name="min_soc_pct" type="int"/><output_port name="pack_id" type="std::string"/></Action>
  <Action ID="bay_insert_pack"><input_port name="pack_id" type="std::string"/></Action>
  <Condition ID="is_connector_seated"/>
  <Action ID="bay_run_motor_test"><input_port name="duration_s" type="int"/></Action>
  <Action ID="bay_log_cycle"><input_port name="pack_id" type="std::string"/></Action>
</TreeNodesModel></root>
