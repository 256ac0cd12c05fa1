<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="CloseDoor">
    </Action>
    <Action ID="IsDoorOpen">
    </Action>
    <Action ID="OpenDoor">
    </Action>
    <Action ID="PassThroughDoor">
    </Action>
    <Action ID="PassThroughWindow">
    </Action>
  </TreeNodesModel>
</root>
