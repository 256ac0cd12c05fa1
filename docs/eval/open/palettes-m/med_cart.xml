<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="NavigateTo"><input_port name="location" type="std::string"/></Action>
  <Action ID="SpeakPrompt"><input_port name="text" type="std::string"/><input_port name="volume" type="int"/></Action>
  <Condition ID="BadgeScanned"><output_port name="nurse_id" type="std::string"/></Condition>
  <Action ID="OpenDrawer"><input_port name="drawer" type="int"/></Action>
  <Condition ID="DrawerEmpty"><input_port name="drawer" type="int"/></Condition>
  <Action ID="CloseDrawer"><input_port name="drawer" type="int"/></Action>
  <Action ID="LogHandoff"><input_port name="order_id" type="std::string"/><input_port name="nurse_id" type="std::string"/><input_port name="status" type="std::string"/></Action>
  <Action ID="CallSecurity"><input_port name="reason" type="std::string"/></Action>
  <Condition ID="IsCorridorBlocked"/>
</TreeNodesModel></root>
