<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DriveTo"><input_port name="row" type="int"/></Action>
  <Condition ID="SoilIsDry"/>
  <Action ID="Water"><input_port name="liters" type="double"/></Action>
</TreeNodesModel></root>
