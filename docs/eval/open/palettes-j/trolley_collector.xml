<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="navigate_to"><input_port name="location" type="std::string"/></Action>
  <Action ID="approach_trolley"/>
  <Action ID="latch_trolley"/>
  <Condition ID="chain_is_full"><input_port name="max_trolleys" type="int"/></Condition>
  <Action ID="release_chain"/>
  <Action ID="sound_horn"><input_port name="duration_s" type="double"/></Action>
  <Condition ID="obstacle_ahead"/>
</TreeNodesModel></root>
