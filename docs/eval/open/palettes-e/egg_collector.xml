<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DriveTo"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Action ID="CollectEggs"><input_port name="nest_row" type="int"/></Action>
  <Action ID="UnloadTray"><input_port name="station" type="std::string"/></Action>
  <Condition ID="TrayFull"/>
</TreeNodesModel></root>
