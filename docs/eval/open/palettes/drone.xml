<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="TakeOff"><input_port name="altitude" type="double"/></Action>
  <Action ID="FlyTo"><input_port name="lat" type="double"/><input_port name="lon" type="double"/></Action>
  <Action ID="TakePhoto"/>
  <Action ID="Land"/>
</TreeNodesModel></root>
