<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ActionIssue1046">
      <input_port name="value" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
