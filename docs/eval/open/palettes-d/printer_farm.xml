<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="GoToPrinter"><input_port name="printer" type="std::string"/></Action>
  <Condition ID="PrintIsFinished"/>
  <Action ID="RemovePart"/>
  <Action ID="WipeBuildPlate"/>
  <Action ID="StartNextJob"><input_port name="file" type="std::string"/></Action>
</TreeNodesModel></root>
