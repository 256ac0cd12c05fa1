<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="move_to_station">
      <input_port name="station" type="std::string"/>
    </Action>
    <Condition ID="gas_levels_safe">
      <input_port name="max_ch4_pct" type="double"/>
    </Condition>
    <Action ID="lidar_scan">
      <input_port name="resolution_cm" type="double"/>
      <input_port name="duration_s" type="int"/>
    </Action>
    <Action ID="retreat_to_portal"/>
    <Action ID="deploy_beacon"/>
    <Action ID="set_headlights">
      <input_port name="brightness_pct" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
