<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="navigate_to"><input_port name="target" type="std::string"/></Action>
  <Action ID="call_elevator"><input_port name="floor" type="int"/></Action>
  <Action ID="wait_seconds"><input_port name="seconds" type="double"/></Action>
  <Condition ID="is_elevator_door_open"/>
  <Action ID="enter_elevator"/>
  <Action ID="ride_to_floor"><input_port name="floor" type="int"/></Action>
  <Action ID="announce"><input_port name="message" type="std::string"/></Action>
  <Action ID="dock_charger"><input_port name="dock" type="std::string"/></Action>
  <Condition ID="is_battery_low"><input_port name="threshold_pct" type="double"/></Condition>
</TreeNodesModel></root>
