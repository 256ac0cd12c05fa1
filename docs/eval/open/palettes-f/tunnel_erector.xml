<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PositionErector">
      <input_port name="ring" type="int"/>
    </Action>
    <Action ID="PlaceSegment">
      <input_port name="segment" type="int"/>
    </Action>
    <Action ID="TorqueBolts">
      <input_port name="torque_nm" type="double"/>
    </Action>
    <Condition ID="SegmentIsSeated"/>
    <Action ID="HaltBoring"/>
  </TreeNodesModel>
</root>
