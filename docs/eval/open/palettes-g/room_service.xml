<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="CollectOrder">
      <input_port name="order_id" type="std::string"/>
    </Action>
    <Action ID="TakeElevator">
      <input_port name="floor" type="int"/>
    </Action>
    <Action ID="GoToRoom">
      <input_port name="room" type="std::string"/>
    </Action>
    <Action ID="RingDoorbell"/>
    <Condition ID="DoorIsOpen"/>
    <Action ID="HandOverTray"/>
    <Action ID="ReturnToKitchen"/>
    <Action ID="PlayGreeting">
      <input_port name="message" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
