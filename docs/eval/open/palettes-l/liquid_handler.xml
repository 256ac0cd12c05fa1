<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="move_to_safe_height"><input_port name="z_mm" type="double"/></Action>
  <Action ID="pick_up_tip"><input_port name="rack" type="std::string"/><input_port name="position" type="int"/></Action>
  <Condition ID="tip_attached"/>
  <Action ID="aspirate"><input_port name="well" type="std::string"/><input_port name="volume_ul" type="double"/><input_port name="speed_ul_s" type="double"/></Action>
  <Action ID="dispense"><input_port name="well" type="std::string"/><input_port name="volume_ul" type="double"/><input_port name="mix_cycles" type="int"/></Action>
  <Action ID="eject_tip"/>
  <Action ID="home_gantry"/>
  <Action ID="read_plate_barcode"><output_port name="barcode" type="std::string"/></Action>
  <Action ID="set_deck_temperature"><input_port name="celsius" type="double"/></Action>
</TreeNodesModel></root>
