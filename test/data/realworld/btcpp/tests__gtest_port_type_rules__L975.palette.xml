<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NodeWithTestPointPorts">
      <input_port name="input" type="TestPoint"/>
      <output_port name="output" type="TestPoint"/>
    </Action>
  </TreeNodesModel>
</root>
