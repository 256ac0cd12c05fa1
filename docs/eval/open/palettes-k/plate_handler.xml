<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="move_plate"><input_port name="from_location" type="std::string"/><input_port name="to_location" type="std::string"/></Action>
  <Action ID="scan_barcode"><output_port name="plate_id" type="std::string"/></Action>
  <Action ID="open_incubator_door"/>
  <Action ID="close_incubator_door"/>
  <Condition ID="is_incubation_complete"><input_port name="plate_id" type="std::string"/></Condition>
  <Action ID="wait_seconds"><input_port name="seconds" type="int"/></Action>
  <Action ID="read_absorbance"><input_port name="plate_id" type="std::string"/><input_port name="wavelength_nm" type="int"/><output_port name="result_file" type="std::string"/></Action>
  <Action ID="upload_result"><input_port name="file" type="std::string"/><input_port name="lims_project" type="std::string"/></Action>
  <Action ID="shake_plate"><input_port name="rpm" type="int"/><input_port name="duration_s" type="int"/></Action>
  <Action ID="remove_lid"><input_port name="location" type="std::string"/></Action>
</TreeNodesModel></root>
