<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PickUpTip">
      <input_port name="rack" type="std::string"/>
    </Action>
    <Action ID="Aspirate">
      <input_port name="well" type="std::string"/>
      <input_port name="volume_ul" type="double"/>
    </Action>
    <Action ID="Dispense">
      <input_port name="well" type="std::string"/>
      <input_port name="volume_ul" type="double"/>
    </Action>
    <Action ID="MixWell">
      <input_port name="well" type="std::string"/>
      <input_port name="cycles" type="int"/>
    </Action>
    <Action ID="EjectTip"/>
    <Action ID="ReadPlateBarcode">
      <output_port name="barcode" type="std::string"/>
    </Action>
    <Action ID="ShakePlate">
      <input_port name="rpm" type="int"/>
      <input_port name="seconds" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
