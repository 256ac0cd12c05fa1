<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ApproachObject">
    </Action>
    <Condition ID="CheckBattery">
    </Condition>
    <Action ID="CloseGripper">
    </Action>
    <Action ID="OpenGripper">
    </Action>
  </TreeNodesModel>
</root>
