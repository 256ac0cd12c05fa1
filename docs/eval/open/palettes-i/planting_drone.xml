<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="takeOff">
      <input_port name="altitude" type="double"/>
    </Action>
    <Action ID="flyToNextSpot">
      <input_port name="spacing" type="double"/>
    </Action>
    <Action ID="drillHole">
      <input_port name="depth" type="double"/>
    </Action>
    <Action ID="dropSeedPod">
      <input_port name="species" type="std::string"/>
    </Action>
    <Action ID="returnHome"/>
    <Action ID="land"/>
    <Condition ID="checkWind">
      <input_port name="maxSpeed" type="double"/>
    </Condition>
    <Action ID="photographSite"/>
  </TreeNodesModel>
</root>
