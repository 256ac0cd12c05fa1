<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DriveForkliftTo"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Action ID="SetForkHeight"><input_port name="height" type="double"/></Action>
  <Action ID="EngagePallet"><input_port name="pallet" type="std::string"/></Action>
  <Action ID="ReleasePallet"/>
</TreeNodesModel></root>
