<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="NavigateToRowStart"><input_port name="row" type="int"/></Action>
  <Action ID="SetNozzleFlow"><input_port name="lpm" type="double"/></Action>
  <Action ID="StartSpraying"/>
  <Action ID="StopSpraying"/>
  <Action ID="FollowRow"><input_port name="row" type="int"/><input_port name="speed_mps" type="double"/></Action>
  <Condition ID="IsWindBelow"><input_port name="max_kmh" type="double"/></Condition>
  <Action ID="PauseFor"><input_port name="seconds" type="int"/></Action>
  <Condition ID="IsTankLevelAbove"><input_port name="percent" type="double"/></Condition>
  <Action ID="ReturnToRefillStation"/>
  <Action ID="CaptureCanopyImage"><input_port name="camera" type="std::string"/></Action>
  <Action ID="LogGpsFix"/>
</TreeNodesModel></root>
