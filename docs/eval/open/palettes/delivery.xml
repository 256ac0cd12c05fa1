<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="NavigateToPose"><input_port name="goal" type="std::string">pose name</input_port></Action>
  <Action ID="PickParcel"><input_port name="parcel_id" type="std::string"/></Action>
  <Action ID="HandOver"/>
  <Action ID="ReturnToDock"/>
</TreeNodesModel></root>
