<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="LoadBag">
      <input_port name="belt" type="std::string"/>
    </Action>
    <Condition ID="CartIsFull">
      <input_port name="max_bags" type="int"/>
    </Condition>
    <Action ID="DriveCartTo">
      <input_port name="location" type="std::string"/>
    </Action>
    <Action ID="UnloadCart"/>
  </TreeNodesModel>
</root>
