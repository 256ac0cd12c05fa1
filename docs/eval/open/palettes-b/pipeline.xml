<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="Ascend"><input_port name="height" type="double"/></Action>
  <Action ID="MoveToWaypoint"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Action ID="UltrasonicScan"><input_port name="duration" type="double"/></Action>
  <Action ID="ReturnHome"/>
</TreeNodesModel></root>
