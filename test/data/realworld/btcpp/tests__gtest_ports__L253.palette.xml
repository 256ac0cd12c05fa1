<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ActionVectorStringIn">
      <input_port name="states" type="std::vector&lt;std::string&gt;"/>
    </Action>
  </TreeNodesModel>
</root>
