<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="attach_to_cable"><input_port name="cable" type="std::string"/></Action>
  <Action ID="climb_to"><input_port name="height_m" type="double"/><input_port name="speed_mps" type="double"/></Action>
  <Action ID="capture_images"><input_port name="count" type="unsigned int"/></Action>
  <Condition ID="surface_damage_detected"/>
  <Action ID="mark_defect"><input_port name="height_m" type="double"/></Action>
  <Action ID="descend"><input_port name="speed_mps" type="double"/></Action>
  <Action ID="detach"/>
  <Action ID="measure_tension"><input_port name="cable" type="std::string"/><output_port name="tension_kn" type="double"/></Action>
  <Condition ID="wind_speed_ok"><input_port name="max_mps" type="double"/></Condition>
</TreeNodesModel></root>
