<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="UnfoldPanel">
      <input_port name="panel" type="std::string"/>
    </Action>
    <Action ID="LockLatch">
      <input_port name="latch" type="std::string"/>
    </Action>
    <Condition ID="PanelIsAligned">
      <input_port name="tolerance_deg" type="double"/>
    </Condition>
    <Action ID="StartCharging"/>
    <Action ID="RotatePanel">
      <input_port name="angle_deg" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
