<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="rideElevator"><input_port name="floor" type="int"/></Action>
  <Action ID="goToDoor"><input_port name="roomNumber" type="std::string"/></Action>
  <Action ID="ringDoorbell"/>
  <Action ID="waitForGuest"><input_port name="timeoutSec" type="int"/></Action>
  <Action ID="openLid"/>
  <Action ID="closeLid"/>
  <Action ID="returnToLobby"/>
  <Condition ID="isLidLocked"/>
  <Action ID="playMusic"><input_port name="track" type="std::string"/></Action>
</TreeNodesModel></root>
