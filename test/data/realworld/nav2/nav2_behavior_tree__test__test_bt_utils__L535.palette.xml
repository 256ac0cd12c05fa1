<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="MillisecondsPort">
      <input_port name="test" type="std::chrono::milliseconds"/>
    </Action>
  </TreeNodesModel>
</root>
