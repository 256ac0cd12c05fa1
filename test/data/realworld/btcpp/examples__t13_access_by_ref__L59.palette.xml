<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PushIntoVector">
      <inout_port name="vector" type="std::vector&lt;int&gt;"/>
      <input_port name="value" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
