<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="LH_PickTip"><input_port name="rack" type="std::string"/></Action>
  <Action ID="LH_Aspirate"><input_port name="well" type="std::string"/><input_port name="volume_ul" type="double"/></Action>
  <Action ID="LH_Dispense"><input_port name="well" type="std::string"/><input_port name="volume_ul" type="double"/></Action>
  <Action ID="LH_MixWell"><input_port name="well" type="std::string"/><input_port name="cycles" type="unsigned"/></Action>
  <Action ID="LH_EjectTip"/>
  <Action ID="LH_HomeArm"/>
  <Condition ID="LH_IsTipAttached"/>
  <Action ID="LH_ReadPlateBarcode"><output_port name="plate_id" type="std::string"/></Action>
  <Action ID="LH_SetTemperature"><input_port name="celsius" type="double"/></Action>
</TreeNodesModel></root>
