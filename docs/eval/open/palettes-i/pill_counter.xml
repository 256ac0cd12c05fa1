<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ScanPrescription">
      <input_port name="rx" type="std::string"/>
    </Action>
    <Action ID="DispensePill">
      <input_port name="canister" type="int"/>
    </Action>
    <Condition ID="TrayCountReached">
      <input_port name="count" type="int"/>
    </Condition>
    <Action ID="PourIntoVial"/>
    <Action ID="CapVial"/>
    <Action ID="PrintLabel">
      <input_port name="rx" type="std::string"/>
    </Action>
    <Action ID="AlertPharmacist"/>
    <Action ID="CleanTray"/>
    <Action ID="RefillCanister">
      <input_port name="canister" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
