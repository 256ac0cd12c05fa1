<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="cupUnderSpout"/>
  <Action ID="placeCup"/>
  <Action ID="grindBeans"><input_port name="grams" type="double"/></Action>
  <Action ID="tampGrounds"/>
  <Action ID="pullShot"><input_port name="seconds" type="double"/></Action>
  <Action ID="steamMilk"><input_port name="temp_c" type="int"/></Action>
  <Action ID="pourMilk"><input_port name="pattern" type="std::string"/></Action>
  <Action ID="serveCup"><input_port name="window" type="std::string"/></Action>
  <Action ID="cleanPortafilter"/>
  <Action ID="addSyrup"><input_port name="flavor" type="std::string"/></Action>
</TreeNodesModel></root>
