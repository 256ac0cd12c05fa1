<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="PickUpTray"><input_port name="station" type="std::string"/></Action>
  <Action ID="GoToTable"><input_port name="table" type="int"/></Action>
  <Condition ID="GuestIsSeated"><input_port name="table" type="int"/></Condition>
  <Action ID="ServeDish"><input_port name="dish" type="std::string"/></Action>
  <Action ID="ReturnToKitchen"/>
</TreeNodesModel></root>
