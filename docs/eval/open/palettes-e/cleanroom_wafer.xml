<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="WaferPresent"><input_port name="slot" type="int"/></Condition>
  <Action ID="AlignWafer"><input_port name="notch_angle" type="double"/></Action>
  <Action ID="TransferWafer"><input_port name="slot" type="int"/><input_port name="station" type="std::string"/></Action>
  <Action ID="ReportFault"><input_port name="code" type="std::string"/></Action>
</TreeNodesModel></root>
