<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="Action_A">
    </Action>
    <Action ID="Action_B">
    </Action>
  </TreeNodesModel>
</root>
