<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PickBookFromBin"/>
    <Action ID="ScanBarcode"/>
    <Action ID="ShelveBook">
      <input_port name="section" type="std::string"/>
    </Action>
    <Action ID="ReportDamagedBook">
      <input_port name="book_id" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
