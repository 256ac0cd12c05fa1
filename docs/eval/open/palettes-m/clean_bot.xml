<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="Clean_GoToRoom"><input_port name="room" type="std::string"/></Action>
  <Condition ID="Clean_IsRoomOccupied"><input_port name="room" type="std::string"/></Condition>
  <Action ID="Clean_Vacuum"><input_port name="room" type="std::string"/><input_port name="power" type="int"/></Action>
  <Action ID="Clean_Mop"><input_port name="room" type="std::string"/><input_port name="water_level" type="int"/></Action>
  <Action ID="Clean_MarkSkipped"><input_port name="room" type="std::string"/></Action>
  <Action ID="Clean_EmptyBin"/>
  <Action ID="Clean_Dock"/>
  <Action ID="Clean_SpotClean"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Action ID="Clean_PlayChime"/>
</TreeNodesModel></root>
