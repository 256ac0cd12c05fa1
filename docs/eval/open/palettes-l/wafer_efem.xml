<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="EFEM_MapFoup"><input_port name="load_port" type="int"/></Action>
  <Condition ID="EFEM_IsSlotOccupied"><input_port name="load_port" type="int"/><input_port name="slot" type="int"/></Condition>
  <Action ID="EFEM_PickWafer"><input_port name="load_port" type="int"/><input_port name="slot" type="int"/></Action>
  <Condition ID="EFEM_VacuumOk"/>
  <Action ID="EFEM_Align"><input_port name="notch_deg" type="double"/></Action>
  <Action ID="EFEM_ReadOcrId"><output_port name="wafer_id" type="std::string"/></Action>
  <Condition ID="EFEM_IsChamberIdle"><input_port name="chamber" type="std::string"/></Condition>
  <Action ID="EFEM_Wait"><input_port name="ms" type="unsigned"/></Action>
  <Action ID="EFEM_PlaceInChamber"><input_port name="chamber" type="std::string"/><input_port name="wafer_id" type="std::string"/></Action>
  <Action ID="EFEM_HomeRobot"/>
  <Action ID="EFEM_PurgeN2"><input_port name="flow_slm" type="double"/></Action>
  <Action ID="EFEM_ReadRfid"><input_port name="load_port" type="int"/><output_port name="carrier_id" type="std::string"/></Action>
</TreeNodesModel></root>
