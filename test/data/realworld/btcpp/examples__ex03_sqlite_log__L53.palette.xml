<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="SaySomething">
      <input_port name="message" type="std::string"/>
    </Action>
    <Action ID="SetTask">
      <input_port name="type" type="std::string"/>
      <output_port name="task" type="Command"/>
    </Action>
  </TreeNodesModel>
</root>
