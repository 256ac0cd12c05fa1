<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="move_to_shelf"><input_port name="aisle" type="int"/><input_port name="bay" type="int"/></Action>
  <Action ID="scan_barcode"><input_port name="expected_sku" type="std::string"/></Action>
  <Action ID="grasp_item"><input_port name="grip_force_n" type="double"/></Action>
  <Action ID="place_in_tote"><input_port name="tote_id" type="std::string"/></Action>
  <Condition ID="is_item_visible"/>
  <Action ID="report_error"><input_port name="code" type="int"/></Action>
</TreeNodesModel></root>
