<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NodeWithVectorPorts">
      <input_port name="input" type="std::vector&lt;double&gt;"/>
    </Action>
  </TreeNodesModel>
</root>
