<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GoToRoom">
      <input_port name="room" type="std::string"/>
    </Action>
    <Action ID="BringPillBox">
      <input_port name="compartment" type="std::string"/>
    </Action>
    <Action ID="SpeakReminder">
      <input_port name="text" type="std::string"/>
    </Action>
    <Condition ID="MedicationConfirmed"/>
    <Action ID="CallCaregiver">
      <input_port name="contact" type="std::string"/>
    </Action>
    <Action ID="PlayMusic">
      <input_port name="playlist" type="std::string"/>
    </Action>
    <Action ID="DimLights">
      <input_port name="level_percent" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
