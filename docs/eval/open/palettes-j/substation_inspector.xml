<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="GoToWaypoint"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Action ID="ThermalScan"><input_port name="target" type="std::string"/></Action>
  <Condition ID="TemperatureOk"><input_port name="target" type="std::string"/><input_port name="max_c" type="double"/></Condition>
  <Action ID="RaiseAlarm"><input_port name="target" type="std::string"/><input_port name="level" type="std::string"/></Action>
  <Action ID="ReadGauge"><input_port name="gauge" type="std::string"/><output_port name="value" type="double"/></Action>
  <Action ID="OpenCabinet"><input_port name="cabinet" type="std::string"/></Action>
</TreeNodesModel></root>
