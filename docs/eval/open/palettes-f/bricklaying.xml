<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PickBrick"/>
    <Action ID="SpreadMortar">
      <input_port name="thickness_mm" type="double"/>
    </Action>
    <Action ID="LayBrick">
      <input_port name="course" type="int"/>
    </Action>
    <Condition ID="BrickIsLevel">
      <input_port name="tolerance_mm" type="double"/>
    </Condition>
    <Action ID="TapBrick">
      <input_port name="force" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
