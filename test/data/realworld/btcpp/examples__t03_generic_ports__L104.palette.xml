<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="CalculateGoal">
      <output_port name="goal" type="Position2D"/>
    </Action>
    <Action ID="PrintTarget">
      <input_port name="target" type="Position2D"/>
    </Action>
  </TreeNodesModel>
</root>
