<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="PersonDetected"/>
  <Action ID="TurnToPerson"/>
  <Action ID="Say"><input_port name="text" type="std::string"/></Action>
  <Action ID="Wait"><input_port name="seconds" type="double"/></Action>
</TreeNodesModel></root>
