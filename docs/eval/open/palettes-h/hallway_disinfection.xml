<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NavigateToHallway">
      <input_port name="hallway" type="std::string"/>
    </Action>
    <Condition ID="HallwayOccupied">
      <input_port name="hallway" type="std::string"/>
    </Condition>
    <Action ID="UVSweep">
      <input_port name="speed_mps" type="double"/>
    </Action>
    <Action ID="SprayDisinfectant">
      <input_port name="duration_s" type="int"/>
    </Action>
    <Action ID="ReturnToDock"/>
    <Action ID="RefillTank"/>
    <Action ID="AnnounceMessage">
      <input_port name="text" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
