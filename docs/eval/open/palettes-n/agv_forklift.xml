<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="fk_driveTo"><input_port name="station" type="std::string"/></Action>
  <Condition ID="fk_isPalletDetected"/>
  <Action ID="fk_setForkHeight"><input_port name="height_m" type="double"/></Action>
  <Action ID="fk_engagePallet"/>
  <Action ID="fk_releasePallet"/>
  <Action ID="fk_honk"><input_port name="times" type="int"/></Action>
  <Action ID="fk_tiltMast"><input_port name="deg" type="double"/></Action>
</TreeNodesModel></root>
