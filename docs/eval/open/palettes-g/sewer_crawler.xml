<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="lower_into_manhole">
      <input_port name="manhole" type="std::string"/>
    </Action>
    <Action ID="crawl_forward">
      <input_port name="distance_m" type="double"/>
      <input_port name="speed_mps" type="double"/>
    </Action>
    <Action ID="scan_pipe_wall">
      <input_port name="degrees" type="int"/>
    </Action>
    <Action ID="winch_back">
      <input_port name="manhole" type="std::string"/>
    </Action>
    <Action ID="start_tether_recovery"/>
    <Action ID="lights_on">
      <input_port name="brightness" type="int"/>
    </Action>
    <Condition ID="detect_blockage"/>
  </TreeNodesModel>
</root>
