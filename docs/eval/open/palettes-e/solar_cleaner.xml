<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveToRow"><input_port name="row" type="int"/></Action>
  <Action ID="BrushPanels"><input_port name="speed" type="double"/></Action>
  <Condition ID="RowIsClean"><input_port name="row" type="int"/></Condition>
  <Action ID="SprayWater"><input_port name="liters" type="double"/></Action>
</TreeNodesModel></root>
