<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="SD_Takeoff"><input_port name="altitude_m" type="double"/></Action>
  <Action ID="SD_SetFlowRate"><input_port name="lpm" type="double"/></Action>
  <Condition ID="SD_TankAbove"><input_port name="percent" type="double"/></Condition>
  <Action ID="SD_ReturnAndRefill"><input_port name="pad" type="std::string"/></Action>
  <Condition ID="SD_WindBelow"><input_port name="max_mps" type="double"/></Condition>
  <Action ID="SD_FlyLane"><input_port name="lane" type="int"/><input_port name="speed_mps" type="double"/><input_port name="altitude_m" type="double"/></Action>
  <Action ID="SD_StopSpray"/>
  <Action ID="SD_Hover"><input_port name="seconds" type="unsigned"/></Action>
  <Action ID="SD_Land"><input_port name="pad" type="std::string"/></Action>
  <Condition ID="SD_CheckRtkFix"/>
  <Action ID="SD_LogCoverage"><input_port name="field" type="std::string"/></Action>
</TreeNodesModel></root>
