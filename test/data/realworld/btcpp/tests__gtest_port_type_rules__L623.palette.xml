<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NodeWithDoublePorts">
      <input_port name="input" type="double"/>
      <output_port name="output" type="double"/>
    </Action>
    <Action ID="NodeWithIntPorts">
      <input_port name="input" type="int"/>
      <output_port name="output" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
