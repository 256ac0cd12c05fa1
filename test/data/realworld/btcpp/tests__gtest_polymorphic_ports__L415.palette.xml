<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="CreateCat">
      <output_port name="out_cat" type="Cat::Ptr"/>
    </Action>
    <Action ID="UpdateAnimal">
      <inout_port name="animal" type="Animal::Ptr"/>
    </Action>
  </TreeNodesModel>
</root>
