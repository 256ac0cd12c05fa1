<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="SetInkColor"><input_port name="color" type="std::string"/></Action>
  <Action ID="DriveToPoint"><input_port name="x" type="double"/><input_port name="y" type="double"/><input_port name="tolerance_m" type="double"/></Action>
  <Action ID="Relocalize"/>
  <Condition ID="HasTotalStationFix"><input_port name="max_error_mm" type="double"/></Condition>
  <Action ID="PrintMark"><input_port name="symbol" type="std::string"/><input_port name="label" type="std::string"/></Action>
  <Action ID="UploadAsBuilt"><input_port name="job_id" type="std::string"/></Action>
  <Action ID="RaisePrintHead"/>
  <Condition ID="EstopPressed"/>
</TreeNodesModel></root>
