<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="IsDoorClosed">
    </Action>
    <Action ID="OpenDoor">
    </Action>
    <Action ID="PassThroughDoor">
    </Action>
    <Action ID="PickLock">
    </Action>
    <Action ID="SmashDoor">
    </Action>
  </TreeNodesModel>
</root>
