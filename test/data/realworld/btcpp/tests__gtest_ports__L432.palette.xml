<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NodeWithDefaultPoints">
      <input_port name="input" type="Point2D"/>
      <input_port name="pointA" type="Point2D"/>
      <input_port name="pointB" type="Point2D"/>
      <input_port name="pointC" type="Point2D"/>
      <input_port name="pointD" type="Point2D"/>
      <input_port name="pointE" type="Point2D"/>
    </Action>
  </TreeNodesModel>
</root>
