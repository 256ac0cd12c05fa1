<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="MoveToSlot">
      <input_port name="rack" type="std::string"/>
      <input_port name="slot" type="int"/>
    </Action>
    <Action ID="GrabCartridge"/>
    <Action ID="InsertIntoDrive">
      <input_port name="drive" type="int"/>
    </Action>
    <Condition ID="BarcodeMatches">
      <input_port name="label" type="std::string"/>
    </Condition>
  </TreeNodesModel>
</root>
