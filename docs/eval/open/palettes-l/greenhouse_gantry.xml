<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="move_gantry"><input_port name="x_m" type="double"/><input_port name="y_m" type="double"/></Action>
  <Action ID="photograph_canopy"><input_port name="tray_id" type="std::string"/></Action>
  <Action ID="lower_sensor_head"><input_port name="depth_mm" type="int"/></Action>
  <Action ID="read_soil_moisture"><output_port name="moisture_pct" type="double"/></Action>
  <Action ID="raise_sensor_head"/>
  <Condition ID="is_below"><input_port name="value" type="double"/><input_port name="threshold" type="double"/></Condition>
  <Action ID="water_tray"><input_port name="ml" type="int"/></Action>
  <Action ID="park_gantry"/>
  <Action ID="dose_fertilizer"><input_port name="ml" type="int"/><input_port name="recipe" type="std::string"/></Action>
  <Action ID="set_grow_lights"><input_port name="intensity_pct" type="int"/></Action>
</TreeNodesModel></root>
