<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveArmTo"><input_port name="pose" type="std::string"/></Action>
  <Action ID="CaptureImage"/>
  <Condition ID="DefectFound"/>
  <Action ID="MarkPart"><input_port name="label" type="std::string"/></Action>
</TreeNodesModel></root>
