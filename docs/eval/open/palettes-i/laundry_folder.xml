<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PickItemFromBasket"/>
    <Condition ID="IsShirt"/>
    <Action ID="FoldShirt"/>
    <Action ID="FoldTowel"/>
    <Action ID="PlaceOnStack">
      <input_port name="stack" type="std::string"/>
    </Action>
    <Condition ID="BasketEmpty"/>
    <Action ID="SteamItem">
      <input_port name="seconds" type="double"/>
    </Action>
    <Action ID="ScanBarcode">
      <output_port name="code" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
