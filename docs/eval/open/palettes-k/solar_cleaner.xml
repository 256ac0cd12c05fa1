<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="transfer_to_row"><input_port name="row" type="int"/></Action>
  <Action ID="set_water_spray"><input_port name="on" type="bool"/><input_port name="flow_lpm" type="double"/></Action>
  <Action ID="brush_on"><input_port name="speed_rpm" type="int"/></Action>
  <Action ID="brush_off"/>
  <Action ID="move_along_row"><input_port name="step_m" type="double"/></Action>
  <Condition ID="at_row_end"/>
  <Condition ID="check_wind_speed"><input_port name="max_ms" type="double"/></Condition>
  <Action ID="park_at_dock"/>
  <Action ID="measure_panel_output"><output_port name="watts" type="double"/></Action>
  <Action ID="log_event"><input_port name="msg" type="std::string"/></Action>
</TreeNodesModel></root>
