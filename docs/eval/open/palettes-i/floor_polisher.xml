<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="lowerHead"/>
    <Action ID="polishPass">
      <input_port name="zone" type="std::string"/>
      <input_port name="rpm" type="int"/>
    </Action>
    <Condition ID="glossReached">
      <input_port name="minLevel" type="int"/>
    </Condition>
    <Action ID="applyDensifier">
      <input_port name="zone" type="std::string"/>
      <input_port name="liters" type="double"/>
    </Action>
    <Action ID="raiseHead"/>
    <Action ID="vacuumSlurry">
      <input_port name="zone" type="std::string"/>
    </Action>
    <Action ID="changePads">
      <input_port name="grit" type="int"/>
    </Action>
    <Action ID="emptyTank"/>
  </TreeNodesModel>
</root>
