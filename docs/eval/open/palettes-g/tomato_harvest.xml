<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="moveToTrellis">
      <input_port name="trellis" type="std::string"/>
    </Action>
    <Action ID="detectRipeTomato">
      <input_port name="min_ripeness" type="double"/>
    </Action>
    <Action ID="pickTomato">
      <input_port name="grip_force_n" type="double"/>
    </Action>
    <Action ID="placeInCrate"/>
    <Action ID="dockAtPackingStation">
      <input_port name="station" type="std::string"/>
    </Action>
    <Action ID="sprayFungicide">
      <input_port name="ml" type="double"/>
    </Action>
    <Condition ID="crateFull"/>
  </TreeNodesModel>
</root>
