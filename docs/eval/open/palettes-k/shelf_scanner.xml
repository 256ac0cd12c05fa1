<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="nav_goto_aisle"><input_port name="aisle" type="std::string"/><input_port name="side" type="std::string"/></Action>
  <Action ID="nav_follow_shelf"><input_port name="length_m" type="double"/><input_port name="speed_mps" type="double"/></Action>
  <Action ID="cam_scan_shelf"><input_port name="aisle" type="std::string"/><output_port name="gap_count" type="int"/></Action>
  <Condition ID="has_gaps"><input_port name="gap_count" type="int"/><input_port name="threshold" type="int"/></Condition>
  <Action ID="report_out_of_stock"><input_port name="aisle" type="std::string"/><input_port name="gap_count" type="int"/></Action>
  <Action ID="nav_dock"/>
  <Action ID="read_price_tags"><input_port name="aisle" type="std::string"/></Action>
  <Condition ID="is_store_open"/>
</TreeNodesModel></root>
