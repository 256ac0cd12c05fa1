<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="isOrderType"><input_port name="drink" type="std::string"/></Condition>
  <Action ID="grabGlass"><input_port name="glassType" type="std::string"/></Action>
  <Condition ID="isGlassDetected"/>
  <Action ID="addIce"><input_port name="cubes" type="int"/></Action>
  <Action ID="pourSpirit"><input_port name="bottle" type="std::string"/><input_port name="ml" type="double"/></Action>
  <Action ID="topUp"><input_port name="mixer" type="std::string"/><input_port name="ml" type="double"/></Action>
  <Action ID="serveAtWindow"><input_port name="window" type="int"/></Action>
  <Action ID="shakeMixer"><input_port name="seconds" type="int"/></Action>
  <Action ID="rinseMixer"/>
</TreeNodesModel></root>
