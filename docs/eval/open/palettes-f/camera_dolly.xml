<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="MoveDollyTo">
      <input_port name="mark" type="std::string"/>
    </Action>
    <Action ID="SetSpeed">
      <input_port name="meters_per_second" type="double"/>
    </Action>
    <Action ID="WaitForCue">
      <input_port name="cue" type="std::string"/>
    </Action>
    <Action ID="StartRecording"/>
    <Action ID="StopRecording"/>
  </TreeNodesModel>
</root>
