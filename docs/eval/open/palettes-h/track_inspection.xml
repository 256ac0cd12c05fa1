<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="SetTrolleySpeed">
      <input_port name="speed_kmh" type="double"/>
    </Action>
    <Action ID="AdvanceDistance">
      <input_port name="distance_m" type="double"/>
    </Action>
    <Action ID="CaptureRailImage">
      <input_port name="camera" type="std::string"/>
    </Action>
    <Condition ID="GaugeWithinTolerance">
      <input_port name="nominal_mm" type="int"/>
      <input_port name="tolerance_mm" type="double"/>
    </Condition>
    <Action ID="SprayPaintMark">
      <input_port name="color" type="std::string"/>
    </Action>
    <Condition ID="ReachedKmMarker">
      <input_port name="km" type="double"/>
    </Condition>
    <Action ID="SendReport">
      <input_port name="channel" type="std::string"/>
    </Action>
    <Action ID="ApplyBrake"/>
    <Action ID="ReadAxleTemp">
      <output_port name="temp_c" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
