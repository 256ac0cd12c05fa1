<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="WalkToDeck">
      <input_port name="deck" type="std::string"/>
    </Action>
    <Action ID="GoToValve">
      <input_port name="valve" type="std::string"/>
    </Action>
    <Action ID="GripHandwheel">
      <input_port name="valve" type="std::string"/>
    </Action>
    <Action ID="TurnValve">
      <input_port name="valve" type="std::string"/>
      <input_port name="direction" type="std::string"/>
      <input_port name="turns" type="double"/>
    </Action>
    <Action ID="ReleaseGrip"/>
    <Condition ID="PressureBelow">
      <input_port name="max_bar" type="double"/>
    </Condition>
    <Action ID="SoundAlarm"/>
    <Action ID="ReturnToShelter"/>
    <Action ID="ReadTagNumber">
      <input_port name="valve" type="std::string"/>
      <output_port name="tag" type="std::string"/>
    </Action>
    <Action ID="LubricateStem">
      <input_port name="valve" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
