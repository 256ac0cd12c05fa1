<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="SprayWater"><input_port name="pressure_bar" type="double"/></Action>
  <Action ID="ApplyFoam"><input_port name="soap" type="std::string"/></Action>
  <Action ID="RunBrushPass"/>
  <Action ID="BlowDry"><input_port name="seconds" type="int"/></Action>
  <Action ID="StopConveyor"/>
</TreeNodesModel></root>
