<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DriveToPoint"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Condition ID="SoilIsRocky"/>
  <Action ID="DigHole"><input_port name="depth_cm" type="double"/></Action>
  <Action ID="PlantSapling"><input_port name="species" type="std::string"/></Action>
  <Action ID="TampSoil"/>
</TreeNodesModel></root>
