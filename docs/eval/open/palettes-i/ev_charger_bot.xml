<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="DriveToBay">
      <input_port name="bay" type="int"/>
    </Action>
    <Action ID="FindChargePort">
      <input_port name="bay" type="int"/>
    </Action>
    <Action ID="PlugConnector">
      <input_port name="bay" type="int"/>
    </Action>
    <Action ID="ChargeVehicle">
      <input_port name="bay" type="int"/>
      <input_port name="kwh" type="double"/>
    </Action>
    <Action ID="UnplugConnector">
      <input_port name="bay" type="int"/>
    </Action>
    <Action ID="NotifyOwner">
      <input_port name="bay" type="int"/>
    </Action>
    <Action ID="ReturnToDock"/>
    <Action ID="ReadPlate">
      <input_port name="bay" type="int"/>
      <output_port name="plate" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
