<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="pickTube"><input_port name="rackSlot" type="std::string"/></Action>
  <Action ID="scanBarcode"><output_port name="sampleId" type="std::string"/></Action>
  <Action ID="placeInCentrifuge"><input_port name="position" type="int"/></Action>
  <Action ID="closeLid"/>
  <Condition ID="isLidLocked"/>
  <Action ID="runCentrifuge"><input_port name="rpm" type="int"/><input_port name="durationSec" type="int"/><input_port name="refrigerated" type="bool"/></Action>
  <Action ID="logSample"><input_port name="sampleId" type="std::string"/><input_port name="note" type="std::string"/></Action>
  <Action ID="decapTube"><input_port name="rackSlot" type="std::string"/></Action>
  <Action ID="openLid"/>
</TreeNodesModel></root>
