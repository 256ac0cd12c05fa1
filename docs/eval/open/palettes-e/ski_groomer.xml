<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DriveToRun"><input_port name="run" type="std::string"/></Action>
  <Action ID="GroomRun"><input_port name="run" type="std::string"/><input_port name="blade_depth_cm" type="int"/></Action>
  <Action ID="ReturnToGarage"/>
  <Condition ID="FreshSnowDetected"/>
</TreeNodesModel></root>
