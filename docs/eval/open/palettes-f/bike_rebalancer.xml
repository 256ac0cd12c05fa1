<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="DriveToStation">
      <input_port name="station" type="std::string"/>
    </Action>
    <Action ID="LoadBike"/>
    <Action ID="UnloadBike"/>
    <Condition ID="StationIsFull"/>
    <Condition ID="TruckIsFull"/>
  </TreeNodesModel>
</root>
