<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Condition ID="IsHealthOk">
      <input_port name="check_name" type="std::string"/>
      <input_port name="health" type="bool"/>
    </Condition>
    <Condition ID="PrintEnum">
      <input_port name="enum" type="BatteryStatus"/>
    </Condition>
  </TreeNodesModel>
</root>
