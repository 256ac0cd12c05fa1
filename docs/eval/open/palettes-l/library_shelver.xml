<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="pickFromTote"><input_port name="slot" type="int"/></Action>
  <Condition ID="verifySpineLabel"><input_port name="callNumber" type="std::string"/></Condition>
  <Action ID="driveToShelf"><input_port name="aisle" type="std::string"/><input_port name="bay" type="int"/></Action>
  <Condition ID="hasShelfSpace"><input_port name="aisle" type="std::string"/><input_port name="bay" type="int"/><input_port name="level" type="int"/></Condition>
  <Action ID="insertBook"><input_port name="level" type="int"/></Action>
  <Action ID="placeOnOverflowCart"/>
  <Action ID="returnToDesk"/>
  <Action ID="announce"><input_port name="text" type="std::string"/></Action>
  <Action ID="dockCharger"/>
  <Action ID="readRfidTag"><output_port name="tagId" type="std::string"/></Action>
</TreeNodesModel></root>
