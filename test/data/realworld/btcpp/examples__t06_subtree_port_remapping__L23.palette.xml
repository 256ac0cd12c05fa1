<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="MoveBase">
      <input_port name="goal" type="Pose2D"/>
    </Action>
    <Action ID="SaySomething">
      <input_port name="message" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
