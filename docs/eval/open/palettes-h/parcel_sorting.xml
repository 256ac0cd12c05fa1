<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PickParcel">
      <input_port name="conveyor" type="std::string"/>
    </Action>
    <Action ID="ScanBarcode"/>
    <Condition ID="IsPriorityParcel"/>
    <Action ID="PlaceInBin">
      <input_port name="bin" type="std::string"/>
    </Action>
    <Action ID="PlaceInRejectChute"/>
    <Action ID="HomeArm"/>
    <Action ID="WeighParcel">
      <output_port name="weight_g" type="double"/>
    </Action>
  </TreeNodesModel>
</root>
