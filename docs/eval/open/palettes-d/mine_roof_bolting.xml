<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveToFace"><input_port name="face" type="std::string"/></Action>
  <Action ID="DrillBoltHole"><input_port name="depth_m" type="double"/></Action>
  <Action ID="InsertRoofBolt"><input_port name="bolt_type" type="std::string"/></Action>
  <Action ID="RetractBoom"/>
  <Condition ID="RoofIsStable"/>
</TreeNodesModel></root>
