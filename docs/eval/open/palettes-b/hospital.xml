<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="TravelToRoom"><input_port name="room" type="std::string"/></Action>
  <Action ID="LoadKit"><input_port name="kit" type="std::string"/></Action>
  <Action ID="UnlockDrawer"><input_port name="drawer" type="int"/></Action>
  <Action ID="AlertNurseStation"><input_port name="station" type="std::string"/></Action>
</TreeNodesModel></root>
