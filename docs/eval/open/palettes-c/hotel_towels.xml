<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GoToRoom">
      <input_port name="room" type="std::string"/>
    </Action>
    <Action ID="KnockOnDoor">
      <input_port name="room" type="std::string"/>
    </Action>
    <Action ID="PlaceTowels">
      <input_port name="count" type="int"/>
    </Action>
    <Action ID="RingReception"/>
  </TreeNodesModel>
</root>
