<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NodeWithDoublePorts">
      <input_port name="input" type="double"/>
      <output_port name="output" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
