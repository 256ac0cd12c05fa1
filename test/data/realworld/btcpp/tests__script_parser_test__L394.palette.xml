<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="SampleNode595">
      <output_port name="find_enemy" type="uint8_t"/>
    </Action>
    <Action ID="TestA">
    </Action>
  </TreeNodesModel>
</root>
