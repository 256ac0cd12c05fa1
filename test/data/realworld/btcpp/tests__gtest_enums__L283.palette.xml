<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ActionWithNodeType">
      <input_port name="type" type="NodeType"/>
    </Action>
  </TreeNodesModel>
</root>
