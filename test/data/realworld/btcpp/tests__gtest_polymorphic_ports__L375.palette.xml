<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="CreateSphynx">
      <output_port name="out_sphynx" type="Sphynx::Ptr"/>
    </Action>
    <Action ID="PrintAnimalName">
      <input_port name="in_animal" type="Animal::Ptr"/>
    </Action>
  </TreeNodesModel>
</root>
