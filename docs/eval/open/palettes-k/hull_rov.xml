<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DiveToDepth"><input_port name="depth_m" type="double"/></Action>
  <Action ID="AttachToHull"/>
  <Condition ID="IsAttached"/>
  <Action ID="StartBrushes"><input_port name="rpm" type="int"/></Action>
  <Action ID="StopBrushes"/>
  <Action ID="CrawlLane"><input_port name="lane" type="int"/><input_port name="length_m" type="double"/></Action>
  <Action ID="ReportProgress"><input_port name="message" type="std::string"/></Action>
  <Action ID="ReleaseFromHull"/>
  <Action ID="Surface"/>
  <Action ID="MeasureBiofouling"><output_port name="coverage_pct" type="double"/></Action>
  <Action ID="SetThrusterGain"><input_port name="gain" type="double"/></Action>
</TreeNodesModel></root>
