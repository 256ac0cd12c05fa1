<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="Fibonacci">
      <input_port name="server_name" type="std::string"/>
      <input_port name="server_timeout" type="std::chrono::milliseconds"/>
      <output_port name="error_code_id" type="uint16_t"/>
      <output_port name="error_msg" type="std::string"/>
      <input_port name="service_name" type="std::string"/>
      <input_port name="order" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
