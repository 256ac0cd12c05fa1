<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="LowerGondolaTo">
      <input_port name="x" type="double"/>
      <input_port name="y" type="double"/>
    </Action>
    <Action ID="SprayCleaner">
      <input_port name="amount_ml" type="int"/>
    </Action>
    <Action ID="WipeWindow"/>
    <Action ID="RaiseGondola"/>
  </TreeNodesModel>
</root>
