<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ActionWithDefaultPort">
      <input_port name="log_name" type="std::string"/>
      <input_port name="message" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
