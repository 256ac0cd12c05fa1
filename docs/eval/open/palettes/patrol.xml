<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="IsBatteryOk"><input_port name="min_percent" type="double"/></Condition>
  <Action ID="GoTo"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Action ID="GoCharge"/>
</TreeNodesModel></root>
