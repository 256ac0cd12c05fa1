<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="EnterManhole"><input_port name="manhole" type="std::string"/></Action>
  <Action ID="CrawlForward"><input_port name="distance_m" type="double"/></Action>
  <Action ID="RecordPipeVideo"><input_port name="seconds" type="int"/></Action>
  <Condition ID="ReachedPipeEnd"/>
  <Action ID="WinchBack"/>
</TreeNodesModel></root>
