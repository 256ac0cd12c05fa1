<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NodeWithStringPorts">
      <input_port name="input" type="std::string"/>
      <output_port name="output" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
