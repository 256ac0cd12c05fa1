<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="UpdatePosition">
      <input_port name="pos_in" type="Point"/>
      <input_port name="x" type="double"/>
      <input_port name="y" type="double"/>
      <output_port name="pos_out" type="Point"/>
    </Action>
  </TreeNodesModel>
</root>
