<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="CrawlToVoid"><input_port name="void_id" type="std::string"/></Action>
  <Action ID="ScanThermal"/>
  <Condition ID="VictimDetected"/>
  <Action ID="DropBeacon"><input_port name="channel" type="int"/></Action>
  <Action ID="CallOut"><input_port name="message" type="std::string"/></Action>
</TreeNodesModel></root>
