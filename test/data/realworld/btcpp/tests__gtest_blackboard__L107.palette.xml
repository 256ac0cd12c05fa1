<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="BB_TestNode">
      <input_port name="in_port" type="int"/>
      <output_port name="out_port" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
