<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DriveToRow"><input_port name="row" type="std::string"/></Action>
  <Action ID="CutCane"><input_port name="length_cm" type="double"/></Action>
  <Action ID="TieCaneToWire"><input_port name="wire" type="int"/></Action>
  <Action ID="ReturnToShed"/>
</TreeNodesModel></root>
