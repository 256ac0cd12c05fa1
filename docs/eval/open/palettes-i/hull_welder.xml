<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="AttachMagnets"/>
    <Action ID="CrawlTo">
      <input_port name="x" type="double"/>
      <input_port name="y" type="double"/>
    </Action>
    <Action ID="WeldSeam">
      <input_port name="length_m" type="double"/>
      <input_port name="speed" type="double"/>
    </Action>
    <Action ID="InspectWeld"/>
    <Action ID="MarkForRepair">
      <input_port name="label" type="std::string"/>
    </Action>
    <Action ID="DetachMagnets"/>
    <Action ID="PreheatPlate">
      <input_port name="temperature_c" type="double"/>
    </Action>
    <Action ID="ReportBattery"/>
  </TreeNodesModel>
</root>
