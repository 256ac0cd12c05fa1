<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveToPanel"><input_port name="panel" type="std::string"/></Action>
  <Action ID="SprayCoat"><input_port name="panel" type="std::string"/><input_port name="nozzle_speed" type="double"/></Action>
  <Condition ID="ThicknessInSpec"><input_port name="panel" type="std::string"/><input_port name="min_microns" type="int"/></Condition>
  <Action ID="PurgeGun"/>
  <Action ID="MixPaint"><input_port name="color" type="std::string"/></Action>
  <Action ID="HomeArm"/>
</TreeNodesModel></root>
