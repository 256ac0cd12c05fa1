<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="goto_bed"><input_port name="bed" type="std::string"/></Action>
  <Condition ID="soil_is_dry"><input_port name="bed" type="std::string"/><input_port name="threshold_pct" type="double"/></Condition>
  <Action ID="water_bed"><input_port name="bed" type="std::string"/><input_port name="liters" type="double"/></Action>
  <Action ID="log_status"><input_port name="bed" type="std::string"/><input_port name="status" type="std::string"/></Action>
  <Action ID="return_to_base"/>
  <Action ID="spray_pesticide"><input_port name="chemical" type="std::string"/><input_port name="ml" type="double"/></Action>
  <Action ID="open_vent"><input_port name="vent" type="int"/></Action>
</TreeNodesModel></root>
