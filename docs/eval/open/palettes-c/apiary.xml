<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="MoveToHive">
      <input_port name="hive" type="std::string"/>
    </Action>
    <Action ID="SmokeHive">
      <input_port name="puffs" type="int"/>
    </Action>
    <Action ID="OpenHiveLid"/>
    <Action ID="WeighFrames">
      <input_port name="frames" type="int"/>
    </Action>
    <Action ID="CloseHiveLid"/>
    <Action ID="RetreatFromHive">
      <input_port name="distance" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
