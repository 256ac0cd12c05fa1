<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="mineDriveTo"><input_port name="waypoint" type="std::string"/><input_port name="max_speed_kph" type="double"/></Action>
  <Condition ID="mineShovelReady"><input_port name="shovel_id" type="std::string"/></Condition>
  <Action ID="mineLoadAtShovel"><input_port name="shovel_id" type="std::string"/><input_port name="tonnes" type="double"/></Action>
  <Action ID="mineDumpAt"><input_port name="site" type="std::string"/></Action>
  <Condition ID="mineGasBelow"><input_port name="gas" type="std::string"/><input_port name="ppm" type="double"/></Condition>
  <Action ID="mineStopAndAlarm"><input_port name="message" type="std::string"/></Action>
  <Action ID="mineRetreatTo"><input_port name="waypoint" type="std::string"/></Action>
  <Action ID="mineRefuel"/>
  <Action ID="mineSoundHorn"><input_port name="blasts" type="int"/></Action>
</TreeNodesModel></root>
