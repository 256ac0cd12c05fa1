<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="ba_is_cup_present"><input_port name="spout" type="std::string"/></Condition>
  <Action ID="ba_grind_beans"><input_port name="grams" type="double"/></Action>
  <Action ID="ba_tamp"/>
  <Action ID="ba_brew_shot"><input_port name="seconds" type="int"/></Action>
  <Action ID="ba_steam_milk"><input_port name="target_temp_c" type="double"/></Action>
  <Action ID="ba_pour"><input_port name="cup" type="std::string"/></Action>
  <Action ID="ba_clean_wand"/>
  <Action ID="ba_dispense_water"><input_port name="ml" type="int"/></Action>
</TreeNodesModel></root>
