<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ActionWithDefaultEmptyVector">
      <input_port name="string_vector" type="std::vector&lt;std::string&gt;"/>
    </Action>
  </TreeNodesModel>
</root>
