<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="Clean_GoToZone"><input_port name="zone" type="std::string"/></Action>
  <Action ID="Clean_SetSuction"><input_port name="level" type="unsigned"/><input_port name="carpet_boost" type="bool"/></Action>
  <Action ID="Clean_MopPass"><input_port name="speed_mps" type="double"/></Action>
  <Condition ID="Clean_IsBinFull"/>
  <Action ID="Clean_EmptyBin"/>
  <Action ID="Clean_Dock"/>
  <Action ID="Clean_SprayDisinfectant"><input_port name="ml" type="int"/></Action>
</TreeNodesModel></root>
