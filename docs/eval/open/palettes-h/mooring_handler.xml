<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GrabLine">
      <input_port name="line" type="std::string"/>
    </Action>
    <Action ID="MoveToBollard">
      <input_port name="bollard" type="std::string"/>
    </Action>
    <Action ID="LoopLineOnBollard">
      <input_port name="turns" type="int"/>
    </Action>
    <Action ID="TensionLine">
      <input_port name="target_kn" type="double"/>
    </Action>
    <Action ID="ReleaseLine">
      <input_port name="line" type="std::string"/>
    </Action>
    <Action ID="SignalBridge">
      <input_port name="message" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
