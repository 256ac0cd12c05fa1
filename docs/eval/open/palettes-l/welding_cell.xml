<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="WC_IsPartPresent"><input_port name="station" type="int"/></Condition>
  <Action ID="WC_ClampFixture"><input_port name="fixture_id" type="std::string"/></Action>
  <Action ID="WC_UnclampFixture"><input_port name="fixture_id" type="std::string"/></Action>
  <Action ID="WC_StartFumeExtraction"><input_port name="fan_pct" type="int"/></Action>
  <Action ID="WC_StopFumeExtraction"/>
  <Action ID="WC_StrikeArc"><input_port name="current_a" type="double"/><input_port name="voltage_v" type="double"/></Action>
  <Action ID="WC_WeldSeam"><input_port name="seam" type="std::string"/><input_port name="travel_mm_s" type="double"/></Action>
  <Action ID="WC_CleanTorch"/>
  <Action ID="WC_MoveHome"/>
  <Action ID="WC_InspectSeam"><input_port name="seam" type="std::string"/><output_port name="porosity_pct" type="double"/></Action>
</TreeNodesModel></root>
