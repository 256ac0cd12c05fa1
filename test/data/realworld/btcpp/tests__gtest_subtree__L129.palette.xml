<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="CopyPorts">
      <input_port name="in" type="std::string"/>
      <output_port name="out" type="std::string"/>
    </Action>
    <Action ID="SaySomething">
      <input_port name="message" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
