<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="SetBladeSpeed"><input_port name="rpm" type="int"/></Action>
  <Action ID="MowStrip"><input_port name="zone" type="std::string"/></Action>
  <Condition ID="ZoneIsMowed"><input_port name="zone" type="std::string"/></Condition>
  <Action ID="ParkInShed"/>
</TreeNodesModel></root>
