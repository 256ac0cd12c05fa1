<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="BackUpAndSpin">
    </Action>
    <Action ID="ComputePathToPose">
    </Action>
    <Action ID="FollowPath">
    </Action>
    <Condition ID="IsStuck">
    </Condition>
  </TreeNodesModel>
</root>
