<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ParamPort">
      <input_port name="test" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
