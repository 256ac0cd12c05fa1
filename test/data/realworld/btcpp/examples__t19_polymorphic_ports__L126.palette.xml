<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="CreateCat">
      <output_port name="animal" type="Cat::Ptr"/>
    </Action>
    <Action ID="CreateSphynx">
      <output_port name="animal" type="Sphynx::Ptr"/>
    </Action>
    <Action ID="SayHi">
      <input_port name="animal" type="Animal::Ptr"/>
    </Action>
  </TreeNodesModel>
</root>
