<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="DriveToBay">
      <input_port name="bay" type="std::string"/>
    </Action>
    <Condition ID="CarNeedsCharge">
      <input_port name="min_percent" type="int"/>
    </Condition>
    <Action ID="ConnectCharger">
      <input_port name="power_kw" type="double"/>
    </Action>
    <Action ID="LogBayStatus">
      <input_port name="bay" type="std::string"/>
      <input_port name="status" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
