<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="identifyCow"><output_port name="cow_id" type="std::string"/></Action>
  <Condition ID="isCowDueForMilking"><input_port name="cow_id" type="std::string"/></Condition>
  <Action ID="openGate"><input_port name="gate" type="std::string"/></Action>
  <Action ID="cleanTeats"><input_port name="duration_s" type="int"/></Action>
  <Action ID="locateTeats"><output_port name="teat_map" type="std::string"/></Action>
  <Action ID="attachCups"><input_port name="teat_map" type="std::string"/></Action>
  <Condition ID="isMilkFlowing"><input_port name="min_flow_kg_min" type="double"/></Condition>
  <Action ID="waitSeconds"><input_port name="seconds" type="int"/></Action>
  <Action ID="detachCups"/>
  <Action ID="dipTeats"/>
  <Action ID="recordYield"><input_port name="cow_id" type="std::string"/></Action>
  <Action ID="sendAlert"><input_port name="message" type="std::string"/></Action>
  <Action ID="dispenseFeed"><input_port name="grams" type="unsigned"/></Action>
</TreeNodesModel></root>
