<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="ScanParcel"><input_port name="parcel_id" type="std::string"/></Action>
  <Action ID="OpenLocker"><input_port name="locker" type="int"/></Action>
  <Action ID="InsertParcel"><input_port name="locker" type="int"/></Action>
  <Action ID="CloseLocker"><input_port name="locker" type="int"/></Action>
  <Action ID="ReportJam"><input_port name="locker" type="int"/></Action>
  <Action ID="ReturnToCart"/>
  <Action ID="PrintReceipt"><input_port name="parcel_id" type="std::string"/></Action>
  <Condition ID="LockerIsEmpty"><input_port name="locker" type="int"/></Condition>
</TreeNodesModel></root>
