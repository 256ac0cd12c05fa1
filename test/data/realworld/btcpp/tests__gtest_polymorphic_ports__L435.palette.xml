<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="CreateCat">
      <output_port name="out_cat" type="Cat::Ptr"/>
    </Action>
    <Action ID="PrintDogName">
      <input_port name="in_dog" type="Dog::Ptr"/>
    </Action>
  </TreeNodesModel>
</root>
