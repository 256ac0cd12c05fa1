<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NodeInPorts">
      <input_port name="int_port" type="int"/>
      <input_port name="any_port" type="MyType"/>
    </Action>
    <Action ID="NodeOutPorts">
      <output_port name="int_port" type="int"/>
      <output_port name="any_port" type="MyType"/>
    </Action>
  </TreeNodesModel>
</root>
