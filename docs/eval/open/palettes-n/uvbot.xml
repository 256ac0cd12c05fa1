<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="uvbot_move_to"><input_port name="room_id" type="std::string"/></Action>
  <Condition ID="uvbot_room_occupied"><input_port name="room_id" type="std::string"/></Condition>
  <Action ID="uvbot_lamp_on"><input_port name="intensity_pct" type="int"/></Action>
  <Action ID="uvbot_lamp_off"/>
  <Action ID="uvbot_rotate"><input_port name="turns" type="double"/></Action>
  <Action ID="uvbot_wait"><input_port name="seconds" type="unsigned"/></Action>
  <Action ID="uvbot_notify_staff"><input_port name="msg" type="std::string"/></Action>
  <Condition ID="uvbot_lamp_hours_ok"><input_port name="max_hours" type="double"/></Condition>
</TreeNodesModel></root>
