<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="GrabLetter"/>
  <Condition ID="ZipCodeIs"><input_port name="code" type="std::string"/></Condition>
  <Action ID="DropInSlot"><input_port name="slot" type="int"/></Action>
</TreeNodesModel></root>
