<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="EnterRoom"><input_port name="room" type="std::string"/></Action>
  <Action ID="VacuumPass"/>
  <Condition ID="FloorIsClean"/>
  <Action ID="ReturnToBase"/>
</TreeNodesModel></root>
