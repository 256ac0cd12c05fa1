<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="OpenStallGate"><input_port name="stall" type="int"/></Action>
  <Condition ID="CowIsPresent"><input_port name="stall" type="int"/></Condition>
  <Action ID="CleanTeats"/>
  <Action ID="AttachTeatCups"/>
  <Action ID="CloseStallGate"><input_port name="stall" type="int"/></Action>
</TreeNodesModel></root>
