<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="grab_bucket"/>
    <Condition ID="is_large_order"/>
    <Action ID="fill_bucket">
      <input_port name="grams" type="int"/>
    </Action>
    <Action ID="serve_at_window">
      <input_port name="window" type="int"/>
    </Action>
    <Action ID="add_butter">
      <input_port name="seconds" type="double"/>
    </Action>
    <Action ID="restock_kernels"/>
  </TreeNodesModel>
</root>
