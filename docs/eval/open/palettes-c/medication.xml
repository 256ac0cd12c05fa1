<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ScanWristband">
      <input_port name="patient_id" type="std::string"/>
    </Action>
    <Condition ID="MedicationInStock">
      <input_port name="drug" type="std::string"/>
    </Condition>
    <Action ID="DispenseDose">
      <input_port name="drug" type="std::string"/>
      <input_port name="dose_mg" type="double"/>
    </Action>
    <Action ID="RequestPharmacyRefill">
      <input_port name="drug" type="std::string"/>
    </Action>
    <Action ID="AlertNurse">
      <input_port name="ward" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
