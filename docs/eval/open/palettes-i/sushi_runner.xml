<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GoToTable">
      <input_port name="table" type="int"/>
    </Action>
    <Action ID="PlayChime"/>
    <Condition ID="PlateTaken">
      <input_port name="table" type="int"/>
    </Condition>
    <Action ID="WaitSeconds">
      <input_port name="seconds" type="double"/>
    </Action>
    <Action ID="ReturnToKitchen"/>
    <Action ID="ScanQrMenu">
      <input_port name="table" type="int"/>
    </Action>
    <Action ID="ClearTable">
      <input_port name="table" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
