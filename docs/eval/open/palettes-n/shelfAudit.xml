<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="saGoToAisle"><input_port name="aisle" type="std::string"/></Action>
  <Action ID="saScanShelf"><input_port name="side" type="std::string"/><output_port name="reportId" type="std::string"/></Action>
  <Condition ID="saPriceTagsMatch"><input_port name="reportId" type="std::string"/></Condition>
  <Action ID="saPhotograph"><input_port name="label" type="std::string"/></Action>
  <Action ID="saNotifyStaff"><input_port name="aisle" type="std::string"/><input_port name="reason" type="std::string"/></Action>
  <Action ID="saReturnToCharger"/>
  <Action ID="saCountCustomers"><output_port name="count" type="int"/></Action>
  <Action ID="saSetDisplayMessage"><input_port name="text" type="std::string"/></Action>
</TreeNodesModel></root>
