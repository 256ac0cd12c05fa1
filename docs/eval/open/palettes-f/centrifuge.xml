<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="LoadTube">
      <input_port name="position" type="int"/>
    </Action>
    <Condition ID="RotorIsBalanced"/>
    <Action ID="AddCounterweight">
      <input_port name="position" type="int"/>
    </Action>
    <Action ID="CloseLid"/>
    <Action ID="Spin">
      <input_port name="rpm" type="int"/>
      <input_port name="minutes" type="int"/>
    </Action>
    <Action ID="NotifyTechnician">
      <input_port name="message" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
