<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="driveToRow"><input_port name="row" type="int"/><input_port name="speed" type="double"/></Action>
  <Condition ID="isSoilDry"><input_port name="thresholdPct" type="double"/></Condition>
  <Action ID="openValve"><input_port name="valveId" type="std::string"/><input_port name="minutes" type="int"/></Action>
  <Action ID="logReading"><input_port name="note" type="std::string"/></Action>
  <Action ID="takePhoto"><input_port name="label" type="std::string"/></Action>
  <Action ID="sprayPesticide"><input_port name="zone" type="std::string"/><input_port name="doseMl" type="int"/></Action>
</TreeNodesModel></root>
