<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="CollectDouble">
      <input_port name="value" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
