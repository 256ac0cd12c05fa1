<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ClimbCable">
      <input_port name="height_m" type="double"/>
    </Action>
    <Action ID="ScanCable">
      <input_port name="mode" type="std::string"/>
    </Action>
    <Action ID="DescendToDeck"/>
    <Action ID="MarkDefect">
      <input_port name="color" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
