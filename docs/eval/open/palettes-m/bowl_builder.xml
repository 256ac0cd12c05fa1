<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="placeBowl"><input_port name="size" type="std::string"/></Action>
  <Action ID="moveToHopper"><input_port name="hopper" type="int"/></Action>
  <Action ID="dispense"><input_port name="grams" type="double"/></Action>
  <Condition ID="checkAddedWeight"><input_port name="expectedGrams" type="double"/><input_port name="toleranceGrams" type="double"/></Condition>
  <Action ID="addDressing"><input_port name="dressing" type="std::string"/><input_port name="ml" type="double"/></Action>
  <Action ID="serveToWindow"><input_port name="orderId" type="std::string"/></Action>
  <Action ID="discardBowl"/>
  <Action ID="cleanHopper"><input_port name="hopper" type="int"/></Action>
  <Action ID="tareScale"/>
</TreeNodesModel></root>
