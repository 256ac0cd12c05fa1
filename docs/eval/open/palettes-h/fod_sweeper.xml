<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="DriveToThreshold">
      <input_port name="runway" type="std::string"/>
    </Action>
    <Action ID="SweepLane">
      <input_port name="lane" type="int"/>
      <input_port name="speed_kmh" type="double"/>
    </Action>
    <Action ID="ExitRunway">
      <input_port name="taxiway" type="std::string"/>
    </Action>
    <Action ID="NotifyTower">
      <input_port name="message" type="std::string"/>
    </Action>
    <Condition ID="FodDetected"/>
    <Action ID="RequestClearance">
      <input_port name="runway" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
