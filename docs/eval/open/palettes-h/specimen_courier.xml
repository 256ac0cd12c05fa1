<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GoToLocation">
      <input_port name="location" type="std::string"/>
    </Action>
    <Action ID="RequestPickup">
      <input_port name="ward" type="std::string"/>
    </Action>
    <Action ID="WaitSeconds">
      <input_port name="seconds" type="int"/>
    </Action>
    <Condition ID="SpecimenLoaded"/>
    <Action ID="LockCompartment">
      <input_port name="code" type="std::string"/>
    </Action>
    <Action ID="UnlockCompartment">
      <input_port name="code" type="std::string"/>
    </Action>
    <Action ID="CallNurse">
      <input_port name="ward" type="std::string"/>
    </Action>
    <Action ID="PlayChime"/>
  </TreeNodesModel>
</root>
