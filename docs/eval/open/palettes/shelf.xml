<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveToShelf"><input_port name="shelf" type="std::string"/></Action>
  <Action ID="ScanBarcode"><output_port name="code" type="std::string"/></Action>
  <Action ID="ReportMissing"><input_port name="shelf" type="std::string"/></Action>
</TreeNodesModel></root>
