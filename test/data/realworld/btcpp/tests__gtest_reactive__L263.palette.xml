<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Condition ID="DynamicCondition">
    </Condition>
    <Action ID="TrackingAction">
    </Action>
  </TreeNodesModel>
</root>
