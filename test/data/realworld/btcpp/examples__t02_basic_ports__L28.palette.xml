<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="SaySomething">
      <input_port name="message" type="std::string"/>
    </Action>
    <Action ID="SaySomething2">
      <input_port name="message" type="std::string"/>
    </Action>
    <Action ID="ThinkWhatToSay">
      <output_port name="text" type="std::string"/>
      <input_port name="message" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
