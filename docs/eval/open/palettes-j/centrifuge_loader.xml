<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="OpenLid"/>
  <Action ID="PickTubeFromRack"/>
  <Action ID="PlaceTubeInSlot"><input_port name="slot" type="int"/></Action>
  <Condition ID="RotorBalanced"/>
  <Action ID="CloseLid"/>
  <Action ID="RunCentrifuge"><input_port name="rpm" type="int"/><input_port name="minutes" type="int"/></Action>
  <Condition ID="RotorStopped"/>
  <Action ID="WaitSeconds"><input_port name="seconds" type="int"/></Action>
  <Action ID="RaiseAlert"><input_port name="message" type="std::string"/></Action>
  <Action ID="ScanTubeBarcode"/>
  <Action ID="SetTemperature"><input_port name="celsius" type="int"/></Action>
</TreeNodesModel></root>
