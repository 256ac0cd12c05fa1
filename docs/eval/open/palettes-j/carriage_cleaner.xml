<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="EnterCarriage"><input_port name="carriage" type="int"/></Action>
  <Action ID="VacuumFloor"><input_port name="power_level" type="int"/></Action>
  <Action ID="WipeSeats"/>
  <Action ID="ExitCarriage"/>
  <Action ID="ReportBlockage"><input_port name="carriage" type="int"/></Action>
  <Action ID="ReturnToDepot"/>
  <Action ID="EmptyBins"/>
  <Action ID="SprayDisinfectant"><input_port name="ml" type="double"/></Action>
</TreeNodesModel></root>
