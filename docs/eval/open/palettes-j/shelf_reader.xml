<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="goToShelf"><input_port name="shelf" type="std::string"/></Action>
  <Action ID="scanSpines"><input_port name="speed" type="double"/></Action>
  <Condition ID="misplacedBooksFound"/>
  <Action ID="notifyLibrarian"><input_port name="shelf" type="std::string"/></Action>
  <Action ID="markShelfVerified"><input_port name="shelf" type="std::string"/></Action>
  <Action ID="returnToCharger"/>
  <Action ID="reshelveBook"><input_port name="call_number" type="std::string"/></Action>
  <Condition ID="batteryLow"/>
</TreeNodesModel></root>
