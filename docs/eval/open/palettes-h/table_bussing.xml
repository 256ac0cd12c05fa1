<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="goToTable">
      <input_port name="table" type="int"/>
    </Action>
    <Action ID="pickUpDish">
      <input_port name="table" type="int"/>
    </Action>
    <Condition ID="tableIsClear">
      <input_port name="table" type="int"/>
    </Condition>
    <Action ID="wipeTable">
      <input_port name="table" type="int"/>
      <input_port name="strokes" type="int"/>
    </Action>
    <Action ID="goToDishPit"/>
    <Action ID="unloadTray"/>
    <Action ID="callStaff">
      <input_port name="message" type="std::string"/>
    </Action>
    <Action ID="greetGuest">
      <input_port name="table" type="int"/>
    </Action>
    <Action ID="refillWater">
      <input_port name="table" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
