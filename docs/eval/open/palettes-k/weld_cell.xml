<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="IsPartPresent"><input_port name="fixture" type="std::string"/></Condition>
  <Action ID="FixtureClamp"><input_port name="fixture" type="std::string"/></Action>
  <Action ID="FixtureUnclamp"><input_port name="fixture" type="std::string"/></Action>
  <Action ID="TouchSense"><input_port name="seam" type="std::string"/><output_port name="offset_mm" type="double"/></Action>
  <Action ID="WeldSeam"><input_port name="seam" type="std::string"/><input_port name="wire_speed_m_min" type="double"/><input_port name="voltage_v" type="double"/><input_port name="offset_mm" type="double"/></Action>
  <Condition ID="BeadPassesInspection"><input_port name="seam" type="std::string"/></Condition>
  <Action ID="CleanTorch"/>
  <Action ID="RequestOperator"><input_port name="message" type="std::string"/></Action>
  <Action ID="MoveHome"/>
  <Action ID="ChangeWireSpool"/>
  <Action ID="SetGasFlow"><input_port name="flow_lpm" type="double"/></Action>
</TreeNodesModel></root>
