<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="CrawlToNextGirder"/>
    <Action ID="ScanWeld">
      <input_port name="resolution" type="int"/>
    </Action>
    <Condition ID="AllGirdersInspected"/>
    <Action ID="UploadReport">
      <input_port name="server" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
