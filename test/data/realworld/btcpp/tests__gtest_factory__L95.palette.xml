<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Condition ID="IsDoorClosed">
    </Condition>
    <Action ID="OpenDoor">
    </Action>
    <Action ID="PassThroughDoor">
    </Action>
  </TreeNodesModel>
</root>
