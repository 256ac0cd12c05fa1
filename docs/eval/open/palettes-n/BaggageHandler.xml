<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="ReadBagTag"/>
  <Condition ID="IsBagOverweight"><input_port name="limit_kg" type="double"/></Condition>
  <Action ID="AttachHeavyLabel"/>
  <Action ID="DivertToBelt"><input_port name="belt" type="int"/></Action>
  <Action ID="WeighBag"><output_port name="weight_kg" type="double"/></Action>
  <Condition ID="ScanForHazmat"/>
  <Action ID="RotateBag"><input_port name="degrees" type="double"/></Action>
</TreeNodesModel></root>
