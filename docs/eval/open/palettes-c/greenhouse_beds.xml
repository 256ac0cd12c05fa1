<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="DriveToBed">
      <input_port name="bed" type="std::string"/>
    </Action>
    <Condition ID="SoilIsDry">
      <input_port name="bed" type="std::string"/>
      <input_port name="threshold" type="double"/>
    </Condition>
    <Action ID="WaterBed">
      <input_port name="bed" type="std::string"/>
      <input_port name="liters" type="double"/>
    </Action>
    <Action ID="MarkBedSkipped">
      <input_port name="bed" type="std::string"/>
    </Action>
    <Action ID="MeasureHumidity"/>
  </TreeNodesModel>
</root>
