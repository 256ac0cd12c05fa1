<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Condition ID="CheckLevel">
      <input_port name="deviceType"/>
      <input_port name="percentage"/>
      <input_port name="isLowBattery"/>
    </Condition>
    <Action ID="SaySomething">
      <input_port name="message" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
