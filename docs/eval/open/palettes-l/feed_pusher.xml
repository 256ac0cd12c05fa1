<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="set_skirt_rotation"><input_port name="rpm" type="int"/></Action>
  <Action ID="push_feed_along"><input_port name="lane" type="std::string"/><input_port name="offset_cm" type="int"/></Action>
  <Condition ID="is_feed_low"><input_port name="lane" type="std::string"/><input_port name="threshold_kg_m" type="double"/></Condition>
  <Action ID="dispense_concentrate"><input_port name="lane" type="std::string"/><input_port name="grams" type="int"/></Action>
  <Action ID="wait_minutes"><input_port name="minutes" type="int"/></Action>
  <Condition ID="is_battery_ok"><input_port name="min_pct" type="int"/></Condition>
  <Action ID="dock_and_charge"/>
  <Action ID="send_alert"><input_port name="text" type="std::string"/></Action>
  <Action ID="drive_route"><input_port name="route" type="std::string"/><input_port name="speed_kmh" type="double"/></Action>
  <Action ID="detect_cow_head"><output_port name="count" type="int"/></Action>
</TreeNodesModel></root>
