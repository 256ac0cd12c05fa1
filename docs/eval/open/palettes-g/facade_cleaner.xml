<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="anchor_to_roof">
      <input_port name="anchor" type="std::string"/>
    </Action>
    <Action ID="lower_by">
      <input_port name="meters" type="double"/>
    </Action>
    <Action ID="spray_panel">
      <input_port name="liters" type="double"/>
    </Action>
    <Action ID="squeegee_pass">
      <input_port name="speed_mps" type="double"/>
    </Action>
    <Condition ID="panel_clean"/>
    <Action ID="winch_up"/>
    <Action ID="measure_wind">
      <output_port name="speed_mps" type="double"/>
    </Action>
    <Action ID="refill_tank">
      <input_port name="liters" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
