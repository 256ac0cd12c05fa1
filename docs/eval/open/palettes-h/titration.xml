<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="FillBurette">
      <input_port name="reagent" type="std::string"/>
      <input_port name="volume_ml" type="double"/>
    </Action>
    <Action ID="PipetteSample">
      <input_port name="volume_ml" type="double"/>
    </Action>
    <Action ID="AddIndicator">
      <input_port name="indicator" type="std::string"/>
      <input_port name="drops" type="int"/>
    </Action>
    <Action ID="DispenseTitrant">
      <input_port name="volume_ml" type="double"/>
    </Action>
    <Condition ID="EndpointReached"/>
    <Action ID="RecordVolume">
      <input_port name="label" type="std::string"/>
    </Action>
    <Action ID="RinseFlask"/>
    <Action ID="CalibratePhProbe">
      <input_port name="buffer_ph" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
