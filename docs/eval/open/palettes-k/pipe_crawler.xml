<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="crawlForward"><input_port name="distance_m" type="double"/><input_port name="speed_mps" type="double"/></Action>
  <Condition ID="isCorrosionDetected"><input_port name="threshold" type="double"/></Condition>
  <Action ID="takeUtReading"><input_port name="label" type="std::string"/><output_port name="thickness_mm" type="double"/></Action>
  <Action ID="logDefect"><input_port name="label" type="std::string"/><input_port name="thickness_mm" type="double"/></Action>
  <Condition ID="isTetherTensionOk"><input_port name="max_newton" type="double"/></Condition>
  <Action ID="stopCrawler"/>
  <Action ID="reelIn"><input_port name="speed_mps" type="double"/></Action>
  <Action ID="captureFrame"><input_port name="label" type="std::string"/></Action>
  <Action ID="setLights"><input_port name="brightness" type="int"/></Action>
</TreeNodesModel></root>
