<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="pcDriveToMarker"><input_port name="marker" type="int"/></Action>
  <Action ID="pcMeasureWallThickness"><output_port name="thickness_mm" type="double"/></Action>
  <Action ID="pcRecalibrateProbe"/>
  <Condition ID="pcThicknessAtLeast"><input_port name="thickness_mm" type="double"/><input_port name="min_mm" type="double"/></Condition>
  <Action ID="pcReportDefect"><input_port name="marker" type="int"/><input_port name="kind" type="std::string"/><input_port name="thickness_mm" type="double"/></Action>
  <Action ID="pcReturnToHatch"/>
  <Action ID="pcTakeThermalImage"><output_port name="image" type="std::string"/></Action>
  <Action ID="pcDeploySealant"><input_port name="marker" type="int"/></Action>
</TreeNodesModel></root>
