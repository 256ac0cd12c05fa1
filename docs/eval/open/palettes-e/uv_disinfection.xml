<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="EnterRoom"><input_port name="room" type="std::string"/></Action>
  <Action ID="AnnounceWarning"><input_port name="message" type="std::string"/></Action>
  <Condition ID="RoomOccupied"/>
  <Action ID="RunUvCycle"><input_port name="minutes" type="int"/></Action>
</TreeNodesModel></root>
