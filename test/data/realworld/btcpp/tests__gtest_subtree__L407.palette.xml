<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NaughtyNav2Node">
    </Action>
  </TreeNodesModel>
</root>
