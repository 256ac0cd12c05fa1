<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="DiveToDepth">
      <input_port name="depth" type="double"/>
    </Action>
    <Action ID="BrushHull">
      <input_port name="pressure" type="double"/>
    </Action>
    <Condition ID="HullSectionClean">
      <input_port name="section" type="std::string"/>
    </Condition>
    <Action ID="Surface"/>
    <Action ID="EmergencyAscend"/>
  </TreeNodesModel>
</root>
