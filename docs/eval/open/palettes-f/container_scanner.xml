<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="DriveToBay">
      <input_port name="bay" type="std::string"/>
    </Action>
    <Action ID="ReadSealNumber"/>
    <Action ID="XRayScan">
      <input_port name="energy_mev" type="double"/>
    </Action>
    <Condition ID="AnomalyDetected"/>
    <Action ID="FlagContainer">
      <input_port name="bay" type="std::string"/>
    </Action>
    <Action ID="ReleaseContainer">
      <input_port name="bay" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
