<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="mix_ration">
      <input_port name="minutes" type="int"/>
    </Action>
    <Action ID="drive_to_pen">
      <input_port name="pen" type="std::string"/>
    </Action>
    <Action ID="dispense_feed">
      <input_port name="pen" type="std::string"/>
      <input_port name="kg" type="double"/>
      <input_port name="ration" type="std::string"/>
    </Action>
    <Action ID="sound_alarm"/>
    <Action ID="return_to_barn"/>
    <Condition ID="feed_bunk_empty">
      <input_port name="pen" type="std::string"/>
    </Condition>
    <Action ID="weigh_wagon">
      <output_port name="kg" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
