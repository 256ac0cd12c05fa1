<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="MoveToBed">
      <input_port name="bed" type="int"/>
    </Action>
    <Action ID="PickRipeCap"/>
    <Condition ID="BasketIsFull"/>
    <Action ID="SwapBasket"/>
  </TreeNodesModel>
</root>
