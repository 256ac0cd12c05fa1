<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="TakeOff"><input_port name="altitude" type="double"/></Action>
  <Action ID="FlyToRack"><input_port name="rack" type="std::string"/><input_port name="height" type="double"/></Action>
  <Action ID="ScanBarcodes"><input_port name="rack" type="std::string"/><input_port name="expected_count" type="int"/></Action>
  <Condition ID="CountMatches"><input_port name="rack" type="std::string"/></Condition>
  <Action ID="FlagDiscrepancy"><input_port name="rack" type="std::string"/><input_port name="note" type="std::string"/></Action>
  <Action ID="ReturnToDock"/>
  <Action ID="Land"/>
  <Condition ID="BatteryAbove"><input_port name="min_percent" type="double"/></Condition>
  <Action ID="PhotographLabel"><input_port name="rack" type="std::string"/></Action>
</TreeNodesModel></root>
