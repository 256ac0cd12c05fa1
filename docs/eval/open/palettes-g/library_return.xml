<root BTCPP_format="4">
  <TreeNodesModel>
    <Condition ID="binEmpty"/>
    <Action ID="grabBook"/>
    <Action ID="scanBarcode">
      <output_port name="barcode" type="std::string"/>
    </Action>
    <Condition ID="isReserved">
      <input_port name="barcode" type="std::string"/>
    </Condition>
    <Action ID="placeOnShelf">
      <input_port name="shelf" type="std::string"/>
    </Action>
    <Action ID="lowerArm"/>
    <Action ID="printReceipt">
      <input_port name="barcode" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
