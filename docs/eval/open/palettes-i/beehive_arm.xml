<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="puff_smoke">
      <input_port name="hive" type="int"/>
      <input_port name="seconds" type="double"/>
    </Action>
    <Condition ID="bees_calm">
      <input_port name="hive" type="int"/>
    </Condition>
    <Action ID="lift_lid">
      <input_port name="hive" type="int"/>
    </Action>
    <Action ID="inspect_frame">
      <input_port name="hive" type="int"/>
      <input_port name="frame" type="int"/>
    </Action>
    <Action ID="replace_lid">
      <input_port name="hive" type="int"/>
    </Action>
    <Action ID="harvest_honey">
      <input_port name="hive" type="int"/>
      <input_port name="kg" type="double"/>
    </Action>
    <Action ID="spray_sugar_water">
      <input_port name="hive" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
