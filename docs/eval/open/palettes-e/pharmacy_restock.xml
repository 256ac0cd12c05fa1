<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="ScanBarcode"><input_port name="expected_sku" type="std::string"/></Action>
  <Action ID="PickBox"><input_port name="sku" type="std::string"/></Action>
  <Action ID="PlaceOnShelf"><input_port name="shelf" type="std::string"/><input_port name="slot" type="int"/></Action>
  <Condition ID="SlotFull"><input_port name="shelf" type="std::string"/><input_port name="slot" type="int"/></Condition>
</TreeNodesModel></root>
