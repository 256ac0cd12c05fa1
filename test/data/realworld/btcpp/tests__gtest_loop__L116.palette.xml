<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="RecordStringValue">
      <input_port name="value"/>
    </Action>
  </TreeNodesModel>
</root>
