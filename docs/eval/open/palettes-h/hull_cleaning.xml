<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="AttachToHull">
      <input_port name="section" type="std::string"/>
    </Action>
    <Action ID="ScrubSection">
      <input_port name="section" type="std::string"/>
      <input_port name="brush_rpm" type="int"/>
    </Action>
    <Condition ID="SectionClean">
      <input_port name="section" type="std::string"/>
    </Condition>
    <Action ID="DetachFromHull"/>
    <Action ID="SurfaceForRecovery"/>
    <Action ID="MeasureHullThickness">
      <input_port name="section" type="std::string"/>
      <output_port name="thickness_mm" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
