<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="AuvDive"><input_port name="depth_m" type="double"/></Action>
  <Action ID="AuvFollowPipeline"><input_port name="segment" type="std::string"/><input_port name="speed_knots" type="double"/></Action>
  <Condition ID="AuvDetectAnomaly"><input_port name="segment" type="std::string"/></Condition>
  <Action ID="AuvTakeStillImages"><input_port name="count" type="unsigned"/><input_port name="strobe" type="bool"/></Action>
  <Action ID="AuvDropMarker"><input_port name="label" type="std::string"/></Action>
  <Action ID="AuvSendAcousticMessage"><input_port name="message" type="std::string"/></Action>
  <Action ID="AuvSurface"/>
  <Condition ID="AuvIsLeakDetected"/>
  <Action ID="AuvSonarSweep"><input_port name="range_m" type="int"/></Action>
</TreeNodesModel></root>
