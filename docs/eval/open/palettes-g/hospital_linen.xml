<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="DockCart">
      <input_port name="cart_id" type="std::string"/>
    </Action>
    <Action ID="NavigateToWard">
      <input_port name="ward" type="std::string"/>
    </Action>
    <Action ID="UnloadLinen">
      <input_port name="ward" type="std::string"/>
      <input_port name="sets" type="int"/>
    </Action>
    <Action ID="UndockCart">
      <input_port name="cart_id" type="std::string"/>
    </Action>
    <Action ID="CallElevator">
      <input_port name="floor" type="int"/>
    </Action>
    <Action ID="ReportStockLevel">
      <input_port name="ward" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
