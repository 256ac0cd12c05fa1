<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="TestableWait">
      <input_port name="error_code_id"/>
      <input_port name="error_msg"/>
    </Action>
  </TreeNodesModel>
</root>
