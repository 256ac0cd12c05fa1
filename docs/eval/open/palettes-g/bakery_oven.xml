<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="SetOvenTemperature">
      <input_port name="celsius" type="double"/>
    </Action>
    <Condition ID="OvenAtTemperature">
      <input_port name="celsius" type="double"/>
    </Condition>
    <Action ID="LoadTray">
      <input_port name="tray" type="int"/>
    </Action>
    <Action ID="ReturnTrayToRack">
      <input_port name="tray" type="int"/>
    </Action>
    <Action ID="StartBakeTimer">
      <input_port name="minutes" type="int"/>
    </Action>
    <Action ID="OpenSteamValve">
      <input_port name="seconds" type="double"/>
    </Action>
    <Action ID="CleanPeel"/>
  </TreeNodesModel>
</root>
