<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="IsDoorOpen"/>
  <Action ID="OpenDoor"/>
  <Action ID="PassThroughDoor"/>
  <Action ID="CallForHelp"/>
</TreeNodesModel></root>
