<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="ApproachTank"><input_port name="tank_id" type="std::string"/></Action>
  <Action ID="LowerSampleProbe"><input_port name="depth_m" type="double"/></Action>
  <Action ID="DrawSample"><input_port name="volume_ml" type="double"/></Action>
  <Action ID="SealVial"/>
  <Action ID="RaiseAlarm"><input_port name="reason" type="std::string"/></Action>
</TreeNodesModel></root>
