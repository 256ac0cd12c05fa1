<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="WalkToCheckpoint"><input_port name="checkpoint" type="std::string"/></Action>
  <Condition ID="AlarmActive"/>
  <Action ID="SoundSiren"><input_port name="seconds" type="double"/></Action>
  <Action ID="LogStatus"><input_port name="message" type="std::string"/></Action>
</TreeNodesModel></root>
