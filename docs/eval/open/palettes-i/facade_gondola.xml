<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="MoveToFloor">
      <input_port name="floor" type="int"/>
    </Action>
    <Action ID="SprayPanes">
      <input_port name="liters" type="double"/>
    </Action>
    <Action ID="WipeWithSqueegee"/>
    <Action ID="DescendFloors">
      <input_port name="count" type="int"/>
    </Action>
    <Condition ID="AtGroundFloor"/>
    <Action ID="ReturnToRoof"/>
    <Condition ID="WindBelow">
      <input_port name="max_mps" type="double"/>
    </Condition>
    <Action ID="RinsePanes"/>
  </TreeNodesModel>
</root>
