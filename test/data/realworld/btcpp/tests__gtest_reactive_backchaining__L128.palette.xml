<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GrabJacket">
    </Action>
    <Condition ID="IsHoldingJacket">
    </Condition>
    <Condition ID="IsNearCloset">
    </Condition>
    <Condition ID="IsWarm">
    </Condition>
    <Action ID="WearJacket">
    </Action>
  </TreeNodesModel>
</root>
