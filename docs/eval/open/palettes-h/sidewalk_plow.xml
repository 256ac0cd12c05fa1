<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="DriveToWaypoint">
      <input_port name="x" type="double"/>
      <input_port name="y" type="double"/>
    </Action>
    <Condition ID="SnowDeeperThan">
      <input_port name="cm" type="double"/>
    </Condition>
    <Action ID="LowerBlade"/>
    <Action ID="PlowStrip">
      <input_port name="length_m" type="double"/>
      <input_port name="speed_mps" type="double"/>
    </Action>
    <Action ID="RaiseBlade"/>
    <Action ID="SpreadSalt">
      <input_port name="grams_per_m2" type="int"/>
    </Action>
    <Action ID="DockToCharger"/>
    <Action ID="TurnOnBeacon"/>
  </TreeNodesModel>
</root>
