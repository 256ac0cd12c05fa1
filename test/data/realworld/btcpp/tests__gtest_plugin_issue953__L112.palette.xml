<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="Issue953Action">
      <input_port name="input"/>
    </Action>
  </TreeNodesModel>
</root>
