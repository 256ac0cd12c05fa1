<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="HC_AttachToHull"/>
  <Action ID="HC_DetachFromHull"/>
  <Condition ID="HC_CheckAdhesion"><input_port name="min_kpa" type="double"/></Condition>
  <Action ID="HC_CrawlTo"><input_port name="frame" type="int"/><input_port name="depth_m" type="double"/></Action>
  <Action ID="HC_SetBrushSpeed"><input_port name="rpm" type="int"/></Action>
  <Action ID="HC_CleanStrip"><input_port name="length_m" type="double"/><input_port name="overlap_pct" type="double"/></Action>
  <Action ID="HC_SendStatus"><input_port name="message" type="std::string"/></Action>
  <Action ID="HC_EmergencyAscend"/>
  <Action ID="HC_MeasureThickness"><output_port name="thickness_mm" type="double"/></Action>
  <Action ID="HC_InspectAnode"><input_port name="anode_id" type="std::string"/></Action>
</TreeNodesModel></root>
