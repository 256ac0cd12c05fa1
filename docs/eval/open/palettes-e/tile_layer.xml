<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="ApplyAdhesive"><input_port name="area_m2" type="double"/></Action>
  <Action ID="FetchTile"><input_port name="tile_type" type="std::string"/></Action>
  <Action ID="PlaceTile"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Condition ID="TileAligned"/>
  <Action ID="ReturnToDock"/>
</TreeNodesModel></root>
