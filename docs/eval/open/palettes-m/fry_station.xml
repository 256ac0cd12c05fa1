<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="OilAtTemperature"><input_port name="target_c" type="double"/><input_port name="tolerance_c" type="double"/></Condition>
  <Action ID="HeatOil"><input_port name="target_c" type="double"/></Action>
  <Action ID="LowerBasket"><input_port name="basket" type="int"/></Action>
  <Action ID="RunTimer"><input_port name="seconds" type="unsigned"/></Action>
  <Action ID="RaiseBasket"><input_port name="basket" type="int"/></Action>
  <Action ID="ShakeBasket"><input_port name="basket" type="int"/></Action>
  <Action ID="NotifyStaff"><input_port name="message" type="std::string"/></Action>
  <Action ID="DrainOil"/>
</TreeNodesModel></root>
