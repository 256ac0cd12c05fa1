<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GoToAisle">
      <input_port name="aisle" type="std::string"/>
    </Action>
    <Action ID="ReplacePriceTags">
      <input_port name="campaign" type="std::string"/>
    </Action>
    <Action ID="NotifyStaff">
      <input_port name="person" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
