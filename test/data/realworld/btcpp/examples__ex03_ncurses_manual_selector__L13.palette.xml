<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Control ID="ManualSelector">
      <input_port name="repeat_last_selection"/>
    </Control>
    <Action ID="SaySomething">
      <input_port name="message" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
