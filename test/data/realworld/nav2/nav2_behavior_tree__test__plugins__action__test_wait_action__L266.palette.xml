<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="TestableWait">
      <input_port name="error_code_id" type="uint16_t"/>
      <input_port name="error_msg" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
