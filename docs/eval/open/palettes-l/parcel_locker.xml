<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="LockerScanLabel"><output_port name="tracking_id" type="std::string"/></Action>
  <Action ID="LockerAssignCompartment"><input_port name="tracking_id" type="std::string"/><input_port name="size" type="std::string"/><output_port name="compartment" type="int"/></Action>
  <Action ID="LockerMoveCarriage"><input_port name="compartment" type="int"/></Action>
  <Action ID="LockerPushParcel"><input_port name="force_n" type="double"/></Action>
  <Action ID="LockerCloseDoor"><input_port name="compartment" type="int"/></Action>
  <Condition ID="LockerIsDoorClosed"><input_port name="compartment" type="int"/></Condition>
  <Action ID="LockerNotifyRecipient"><input_port name="tracking_id" type="std::string"/><input_port name="channel" type="std::string"/></Action>
  <Action ID="LockerRejectToChute"><input_port name="reason" type="std::string"/></Action>
  <Action ID="LockerRunSelfTest"/>
  <Action ID="LockerSetHeater"><input_port name="setpoint_c" type="double"/></Action>
</TreeNodesModel></root>
