<root BTCPP_format="4">
  <TreeNodesModel>
    <Condition ID="VehicleInPosition"/>
    <Action ID="ApplyPreSoak">
      <input_port name="seconds" type="int"/>
    </Action>
    <Action ID="GantryPass">
      <input_port name="speed_mps" type="double"/>
      <input_port name="brushes" type="bool"/>
    </Action>
    <Condition ID="WaxSelected"/>
    <Action ID="ApplyWax">
      <input_port name="seconds" type="int"/>
    </Action>
    <Action ID="SpotFreeRinse"/>
    <Action ID="DryerPass">
      <input_port name="speed_mps" type="double"/>
    </Action>
    <Action ID="EmergencyStop"/>
    <Action ID="OpenExitGate"/>
    <Action ID="DispenseTokens">
      <input_port name="count" type="int"/>
    </Action>
    <Action ID="UnderbodySpray">
      <input_port name="seconds" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
