<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="sp_undock"/>
  <Action ID="sp_goto_row"><input_port name="row" type="std::string"/></Action>
  <Action ID="sp_brush_on"><input_port name="rpm" type="int"/></Action>
  <Action ID="sp_brush_off"/>
  <Action ID="sp_traverse"><input_port name="direction" type="std::string"/><input_port name="speed_mm_s" type="double"/></Action>
  <Action ID="sp_set_spray"><input_port name="enabled" type="bool"/><input_port name="ml_per_m" type="double"/></Action>
  <Condition ID="sp_water_ok"><input_port name="min_liters" type="double"/></Condition>
  <Action ID="sp_return_dock"/>
  <Action ID="sp_read_irradiance"><output_port name="w_m2" type="double"/></Action>
  <Action ID="sp_log_event"><input_port name="msg" type="std::string"/></Action>
</TreeNodesModel></root>
