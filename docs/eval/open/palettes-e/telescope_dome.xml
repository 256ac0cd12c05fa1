<root BTCPP_format="4"><TreeNodesModel>
  <Condition ID="SkyIsClear"/>
  <Action ID="OpenShutter"/>
  <Action ID="RotateDome"><input_port name="azimuth_deg" type="double"/></Action>
  <Action ID="CaptureFrame"><input_port name="exposure_s" type="double"/><input_port name="filter" type="std::string"/></Action>
  <Action ID="CloseShutter"/>
</TreeNodesModel></root>
