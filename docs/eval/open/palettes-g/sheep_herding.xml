<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="FlyToWaypoint">
      <input_port name="waypoint" type="std::string"/>
      <input_port name="altitude_m" type="double"/>
    </Action>
    <Condition ID="AllSheepPresent">
      <input_port name="expected" type="int"/>
    </Condition>
    <Action ID="SearchForStragglers">
      <input_port name="radius_m" type="double"/>
    </Action>
    <Action ID="PushFlock">
      <input_port name="target" type="std::string"/>
    </Action>
    <Condition ID="FlockInPen">
      <input_port name="pen" type="std::string"/>
    </Condition>
    <Action ID="CloseGate">
      <input_port name="gate" type="std::string"/>
    </Action>
    <Action ID="ReturnToBase"/>
    <Action ID="PlayBarkSound">
      <input_port name="volume" type="int"/>
    </Action>
    <Action ID="LandNow"/>
  </TreeNodesModel>
</root>
