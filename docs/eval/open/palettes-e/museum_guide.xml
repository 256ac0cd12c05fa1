<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="GoToExhibit"><input_port name="exhibit" type="std::string"/></Action>
  <Action ID="Narrate"><input_port name="script" type="std::string"/><input_port name="language" type="std::string"/></Action>
  <Condition ID="VisitorsFollowing"/>
  <Action ID="PlayChime"/>
</TreeNodesModel></root>
