<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PositionDrill">
      <input_port name="x" type="double"/>
      <input_port name="y" type="double"/>
    </Action>
    <Action ID="DrillHole">
      <input_port name="depth" type="double"/>
      <input_port name="diameter" type="double"/>
    </Action>
    <Action ID="InsertAnchor">
      <input_port name="anchor_type" type="std::string"/>
    </Action>
    <Action ID="RetractDrill"/>
  </TreeNodesModel>
</root>
