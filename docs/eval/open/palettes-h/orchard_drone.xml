<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="takeOff">
      <input_port name="altitude_m" type="double"/>
    </Action>
    <Action ID="flyToRow">
      <input_port name="row" type="int"/>
    </Action>
    <Condition ID="windTooStrong">
      <input_port name="max_kmh" type="double"/>
    </Condition>
    <Action ID="hover">
      <input_port name="seconds" type="int"/>
    </Action>
    <Action ID="sprayRow">
      <input_port name="row" type="int"/>
      <input_port name="flow_lpm" type="double"/>
      <input_port name="speed_mps" type="double"/>
    </Action>
    <Action ID="land"/>
    <Action ID="refillTank"/>
    <Condition ID="checkBattery">
      <input_port name="min_pct" type="int"/>
    </Condition>
  </TreeNodesModel>
</root>
