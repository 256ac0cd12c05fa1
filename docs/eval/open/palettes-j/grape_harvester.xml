<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DriveToRow"><input_port name="row" type="int"/></Action>
  <Condition ID="RipeBunchVisible"/>
  <Action ID="CutBunch"><input_port name="grip_force" type="double"/></Action>
  <Action ID="PlaceInCrate"/>
  <Action ID="ReturnToShed"/>
  <Action ID="MeasureSugarLevel"><input_port name="row" type="int"/><output_port name="brix" type="double"/></Action>
  <Condition ID="CrateIsFull"/>
</TreeNodesModel></root>
