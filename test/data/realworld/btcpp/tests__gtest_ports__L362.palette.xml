<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="DefaultTestAction">
      <input_port name="answer" type="int"/>
      <input_port name="greeting" type="std::string"/>
      <input_port name="pos" type="Point2D"/>
    </Action>
  </TreeNodesModel>
</root>
