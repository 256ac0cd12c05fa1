<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NavigateToGate">
      <input_port name="gate" type="std::string"/>
      <input_port name="speed" type="double"/>
    </Action>
    <Action ID="VerifyBoardingPass">
      <input_port name="flight" type="std::string"/>
    </Action>
    <Action ID="StopChair"/>
    <Action ID="CallAssistanceDesk"/>
    <Action ID="AnnounceBoarding">
      <input_port name="flight" type="std::string"/>
    </Action>
    <Action ID="PrintBagTag">
      <input_port name="flight" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
