<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="DriveLane">
      <input_port name="lane" type="std::string"/>
    </Action>
    <Action ID="PushFeed"/>
    <Condition ID="FeedRunningLow"/>
    <Action ID="SoundBuzzer"/>
    <Action ID="ReturnToDock"/>
  </TreeNodesModel>
</root>
