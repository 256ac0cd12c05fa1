<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="WtrMapCassette"><input_port name="port" type="int"/></Action>
  <Action ID="WtrPickFromFoup"><input_port name="port" type="int"/><input_port name="slot" type="int"/></Action>
  <Action ID="WtrPlaceToAligner"/>
  <Action ID="WtrAlign"><input_port name="notch_angle_deg" type="double"/></Action>
  <Action ID="WtrPickFromAligner"/>
  <Condition ID="IsChamberReady"><input_port name="chamber" type="std::string"/></Condition>
  <Action ID="WtrPlaceToChamber"><input_port name="chamber" type="std::string"/></Action>
  <Action ID="WtrWaitMs"><input_port name="ms" type="unsigned"/></Action>
  <Action ID="WtrHome"/>
  <Action ID="WtrReadOcr"><output_port name="wafer_id" type="std::string"/></Action>
  <Action ID="PurgeLoadlock"><input_port name="duration_s" type="int"/></Action>
</TreeNodesModel></root>
