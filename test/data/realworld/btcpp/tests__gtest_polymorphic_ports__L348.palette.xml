<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="CreateCat">
      <output_port name="out_cat" type="Cat::Ptr"/>
    </Action>
    <Action ID="PrintAnimalName">
      <input_port name="in_animal" type="Animal::Ptr"/>
    </Action>
    <Action ID="PrintCatName">
      <input_port name="in_cat" type="Cat::Ptr"/>
    </Action>
  </TreeNodesModel>
</root>
