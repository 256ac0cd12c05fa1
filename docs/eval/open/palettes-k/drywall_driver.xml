<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="PositionScrewdriver"><input_port name="x_mm" type="double"/><input_port name="y_mm" type="double"/></Action>
  <Action ID="FeedScrew"/>
  <Action ID="DriveScrew"><input_port name="torque_nm" type="double"/><input_port name="depth_mm" type="double"/></Action>
  <Condition ID="IsScrewSeated"/>
  <Action ID="BackOutScrew"/>
  <Action ID="MarkSkipped"><input_port name="x_mm" type="double"/><input_port name="y_mm" type="double"/></Action>
  <Action ID="RetractTool"/>
  <Action ID="ScanStudLine"><output_port name="stud_x_mm" type="double"/></Action>
  <Action ID="ChangeBit"><input_port name="bit" type="std::string"/></Action>
</TreeNodesModel></root>
