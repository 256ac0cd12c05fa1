<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="launch_from_trap">
      <input_port name="station" type="std::string"/>
    </Action>
    <Action ID="advance_segment">
      <input_port name="length_m" type="double"/>
    </Action>
    <Condition ID="wall_thickness_above">
      <input_port name="min_mm" type="double"/>
    </Condition>
    <Action ID="record_anomaly">
      <input_port name="label" type="std::string"/>
    </Action>
    <Condition ID="receiver_trap_reached"/>
    <Action ID="upload_log">
      <input_port name="station" type="std::string"/>
    </Action>
    <Action ID="calibrate_ut_sensor"/>
    <Action ID="check_battery">
      <input_port name="min_percent" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
