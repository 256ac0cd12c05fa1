<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GoToRow">
      <input_port name="row" type="std::string"/>
    </Action>
    <Action ID="PickUpLitter"/>
    <Condition ID="RowIsClean"/>
    <Action ID="WipeSeats"/>
    <Action ID="ReportToStaff">
      <input_port name="message" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
