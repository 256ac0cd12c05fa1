<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="moveToBay">
      <input_port name="aisle" type="std::string"/>
      <input_port name="bay" type="int"/>
    </Action>
    <Action ID="pullProductForward">
      <input_port name="shelf" type="int"/>
      <input_port name="depth_cm" type="double"/>
    </Action>
    <Condition ID="shelfIsFronted">
      <input_port name="shelf" type="int"/>
    </Condition>
    <Action ID="photographBay">
      <input_port name="resolution" type="std::string"/>
    </Action>
    <Action ID="scanPriceTags">
      <input_port name="shelf" type="int"/>
    </Action>
    <Action ID="returnToBase"/>
  </TreeNodesModel>
</root>
