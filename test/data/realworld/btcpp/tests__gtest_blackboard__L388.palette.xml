<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Condition ID="ComparisonNode">
      <input_port name="first" type="int32_t"/>
      <input_port name="second" type="int32_t"/>
      <input_port name="operator" type="std::string"/>
    </Condition>
  </TreeNodesModel>
</root>
