<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="SimpleOutput">
      <output_port name="output" type="bool"/>
    </Action>
    <Action ID="TestA">
    </Action>
    <Action ID="TestB">
    </Action>
  </TreeNodesModel>
</root>
