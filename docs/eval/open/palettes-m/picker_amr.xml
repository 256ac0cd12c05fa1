<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveToBin"><input_port name="bin_id" type="std::string"/></Action>
  <Action ID="PickItem"><input_port name="sku" type="std::string"/><input_port name="quantity" type="int"/></Action>
  <Condition ID="ItemInGripper"/>
  <Action ID="DropToTote"><input_port name="tote" type="std::string"/></Action>
  <Action ID="ReportShortPick"><input_port name="bin_id" type="std::string"/><input_port name="sku" type="std::string"/></Action>
  <Action ID="GoToPackStation"><input_port name="station" type="std::string"/></Action>
  <Action ID="ScanTote"><input_port name="tote" type="std::string"/></Action>
  <Action ID="ChargeBattery"><input_port name="target_pct" type="double"/></Action>
</TreeNodesModel></root>
