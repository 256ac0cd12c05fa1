<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="TakeOff">
      <input_port name="altitude" type="double" default="10">Altitude to climb to (m).</input_port>
    </Action>
    <Action ID="Land"/>
    <Action ID="HoverInPlace">
      <input_port name="seconds" type="double" required="true">How long to hover (s).</input_port>
    </Action>
    <Condition ID="BatteryOk"/>
  </TreeNodesModel>
</root>
