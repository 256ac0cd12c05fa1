<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="CrawlTo"><input_port name="waypoint" type="std::string"/></Action>
  <Action ID="MeasureDose"><input_port name="duration_s" type="int"/></Action>
  <Condition ID="DoseAboveLimit"><input_port name="limit_msv" type="double"/></Condition>
  <Action ID="LogReading"><input_port name="tag" type="std::string"/></Action>
  <Action ID="RetreatToHatch"/>
</TreeNodesModel></root>
