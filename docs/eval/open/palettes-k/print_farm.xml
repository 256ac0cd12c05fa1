<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="gantry_move_to"><input_port name="station" type="std::string"/></Action>
  <Condition ID="printer_is_job_done"><input_port name="printer" type="std::string"/></Condition>
  <Action ID="wait_s"><input_port name="seconds" type="int"/></Action>
  <Action ID="bed_remove"><input_port name="printer" type="std::string"/></Action>
  <Action ID="bed_flex_release"/>
  <Condition ID="is_part_released"/>
  <Action ID="drop_part_in_bin"><input_port name="bin" type="std::string"/></Action>
  <Action ID="bed_install"><input_port name="printer" type="std::string"/></Action>
  <Action ID="printer_start_job"><input_port name="printer" type="std::string"/><input_port name="gcode" type="std::string"/></Action>
  <Action ID="printer_preheat"><input_port name="printer" type="std::string"/><input_port name="temp_c" type="int"/></Action>
  <Action ID="camera_snapshot"><input_port name="printer" type="std::string"/></Action>
</TreeNodesModel></root>
