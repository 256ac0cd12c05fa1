<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="SA_MoveToAisle"><input_port name="aisle" type="int"/><input_port name="side" type="std::string"/></Action>
  <Action ID="SA_CaptureShelfImage"><input_port name="camera" type="std::string"/><output_port name="image_path" type="std::string"/></Action>
  <Action ID="SA_DetectPriceTags"><input_port name="image_path" type="std::string"/><input_port name="min_confidence" type="double"/><output_port name="tag_count" type="int"/></Action>
  <Action ID="SA_UploadReport"><input_port name="image_path" type="std::string"/><input_port name="tag_count" type="int"/></Action>
  <Action ID="SA_FlagForHuman"><input_port name="reason" type="std::string"/></Action>
  <Condition ID="SA_IsAisleBlocked"><input_port name="aisle" type="int"/></Condition>
  <Action ID="SA_ReturnHome"/>
</TreeNodesModel></root>
