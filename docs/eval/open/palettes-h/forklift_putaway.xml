<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="drive_to">
      <input_port name="location" type="std::string"/>
    </Action>
    <Action ID="lift_pallet">
      <input_port name="height_m" type="double"/>
    </Action>
    <Condition ID="is_slot_free">
      <input_port name="slot" type="std::string"/>
    </Condition>
    <Action ID="place_pallet">
      <input_port name="location" type="std::string"/>
    </Action>
    <Action ID="sound_horn">
      <input_port name="seconds" type="double"/>
    </Action>
    <Action ID="charge_battery"/>
    <Action ID="tilt_mast">
      <input_port name="angle_deg" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
