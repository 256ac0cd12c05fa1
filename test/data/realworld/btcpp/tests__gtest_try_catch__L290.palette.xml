<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Condition ID="AlwaysRunning">
    </Condition>
    <Action ID="CountCatch">
    </Action>
  </TreeNodesModel>
</root>
