<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="MoveTo">
      <input_port name="x" type="double"/>
      <input_port name="y" type="double"/>
    </Action>
    <Action ID="SprayLineTo">
      <input_port name="x" type="double"/>
      <input_port name="y" type="double"/>
      <input_port name="width_cm" type="double"/>
    </Action>
    <Action ID="RefillPaint"/>
    <Condition ID="PaintTankLow"/>
  </TreeNodesModel>
</root>
