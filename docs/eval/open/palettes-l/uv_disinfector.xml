<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="navigateTo"><input_port name="room" type="std::string"/></Action>
  <Action ID="playAnnouncement"><input_port name="message" type="std::string"/></Action>
  <Action ID="showWarningSign"><input_port name="visible" type="bool"/></Action>
  <Action ID="lampsOn"><input_port name="intensityPct" type="int"/></Action>
  <Action ID="lampsOff"/>
  <Action ID="holdPosition"><input_port name="seconds" type="int"/></Action>
  <Condition ID="isPersonDetected"/>
  <Action ID="returnToCloset"/>
  <Action ID="logDose"><input_port name="room" type="std::string"/><output_port name="doseMjCm2" type="double"/></Action>
  <Action ID="checkLampHours"><output_port name="hours" type="int"/></Action>
</TreeNodesModel></root>
