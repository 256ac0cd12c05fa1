<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="OpenDishwasherDoor"/>
  <Action ID="PullOutRack"><input_port name="rack" type="std::string"/></Action>
  <Action ID="PickDishFromSink"/>
  <Action ID="PlaceDishInRack"><input_port name="rack" type="std::string"/></Action>
  <Condition ID="SinkIsEmpty"/>
  <Action ID="PushInRack"><input_port name="rack" type="std::string"/></Action>
  <Action ID="CloseDishwasherDoor"/>
  <Action ID="StartWashCycle"><input_port name="program" type="std::string"/><input_port name="temperature_c" type="int"/></Action>
  <Action ID="AddDetergentTab"/>
  <Action ID="ScrapeLeftovers"/>
</TreeNodesModel></root>
