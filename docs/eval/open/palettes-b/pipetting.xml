<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="PickUpTip"/>
  <Action ID="Aspirate"><input_port name="reservoir" type="std::string"/><input_port name="volume_ml" type="double"/></Action>
  <Action ID="Dispense"><input_port name="plate" type="std::string"/></Action>
  <Action ID="EjectTip"/>
</TreeNodesModel></root>
