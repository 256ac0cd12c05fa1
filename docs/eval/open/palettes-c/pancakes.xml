<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PourBatter">
      <input_port name="amount_ml" type="int"/>
    </Action>
    <Action ID="FlipPancake"/>
    <Condition ID="PancakeIsGolden"/>
    <Action ID="ServePancake">
      <input_port name="plate" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
