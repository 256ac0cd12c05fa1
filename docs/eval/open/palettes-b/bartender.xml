<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="PlaceGlass"/>
  <Action ID="Pour"><input_port name="liquid" type="std::string"/><input_port name="liters" type="double"/></Action>
  <Action ID="ServeDrink"><input_port name="seat" type="int"/></Action>
</TreeNodesModel></root>
