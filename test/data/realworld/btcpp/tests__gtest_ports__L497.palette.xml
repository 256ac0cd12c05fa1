<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NodeWithDefaultStrings">
      <input_port name="input" type="std::string"/>
      <input_port name="msgA" type="std::string"/>
      <input_port name="msgB" type="std::string"/>
      <input_port name="msgC" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
