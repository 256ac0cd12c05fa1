<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="StopCutterhead"/>
  <Action ID="LockCutterhead"/>
  <Action ID="EqualizeChamberPressure"><input_port name="bar" type="double"/></Action>
  <Action ID="ReplaceDiscCutter"><input_port name="position" type="int"/></Action>
  <Action ID="TorqueBolts"><input_port name="position" type="int"/><input_port name="torque_nm" type="double"/></Action>
  <Action ID="UnlockCutterhead"/>
  <Action ID="AbortAndSecure"><input_port name="reason" type="std::string"/></Action>
  <Action ID="InspectCutterWear"><input_port name="position" type="int"/><output_port name="wear_mm" type="double"/></Action>
  <Action ID="FlushSlurry"/>
</TreeNodesModel></root>
