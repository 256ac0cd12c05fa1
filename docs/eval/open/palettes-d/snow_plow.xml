<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DriveTo"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Action ID="LowerBlade"/>
  <Action ID="RaiseBlade"/>
  <Action ID="SpreadSalt"><input_port name="kg" type="double"/></Action>
</TreeNodesModel></root>
