<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="FlyTo">
      <input_port name="x" type="double"/>
      <input_port name="y" type="double"/>
      <input_port name="z" type="double"/>
    </Action>
    <Action ID="CleanLens"/>
    <Condition ID="LampIsWorking"/>
    <Action ID="ReplaceBulb"/>
    <Action ID="Land"/>
  </TreeNodesModel>
</root>
