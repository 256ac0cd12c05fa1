<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="FryerCheckOilTemp"><input_port name="min_celsius" type="double"/></Condition>
  <Action ID="FryerHeatOil"><input_port name="target_celsius" type="double"/></Action>
  <Action ID="FryerLowerBasket"><input_port name="basket" type="int"/></Action>
  <Action ID="FryerRaiseBasket"><input_port name="basket" type="int"/></Action>
  <Action ID="FryerShakeBasket"><input_port name="basket" type="int"/></Action>
  <Action ID="FryerWait"><input_port name="seconds" type="int"/></Action>
  <Action ID="DumpIntoHoldingBin"><input_port name="basket" type="int"/><input_port name="bin" type="std::string"/></Action>
  <Action ID="AnnounceOrderReady"><input_port name="order_id" type="std::string"/></Action>
  <Action ID="SaltFries"><input_port name="grams" type="double"/></Action>
  <Action ID="FryerFilterOil"/>
</TreeNodesModel></root>
