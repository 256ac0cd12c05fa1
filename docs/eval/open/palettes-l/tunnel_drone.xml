<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="UavTakeoff"><input_port name="altitude_m" type="double"/></Action>
  <Action ID="UavSetFloodlights"><input_port name="lumens" type="int"/></Action>
  <Action ID="UavFlySegment"><input_port name="from_chainage_m" type="double"/><input_port name="to_chainage_m" type="double"/><input_port name="speed_mps" type="double"/></Action>
  <Action ID="UavRecordLidar"><input_port name="rate_hz" type="int"/></Action>
  <Action ID="UavCaptureCrackImages"><input_port name="interval_m" type="double"/></Action>
  <Condition ID="UavBatteryAbove"><input_port name="min_pct" type="int"/></Condition>
  <Action ID="UavReturnToLaunch"/>
  <Action ID="UavLand"/>
  <Action ID="UavHover"><input_port name="seconds" type="double"/></Action>
  <Action ID="UavDropMarker"><input_port name="label" type="std::string"/></Action>
  <Condition ID="UavIsLinkHealthy"><input_port name="min_rssi_dbm" type="int"/></Condition>
</TreeNodesModel></root>
