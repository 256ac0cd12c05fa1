<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NodeWithPorts">
      <input_port name="in_port_A" type="int"/>
      <input_port name="in_port_B" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
