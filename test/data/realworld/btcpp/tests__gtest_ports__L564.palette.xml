<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="NodeWithDefaultNullptr">
      <input_port name="input" type="std::shared_ptr&lt;TestStruct&gt;"/>
      <input_port name="opt_A" type="std::optional&lt;Point2D&gt;"/>
      <input_port name="opt_B" type="std::optional&lt;std::string&gt;"/>
      <input_port name="ptr_A" type="std::shared_ptr&lt;Point2D&gt;"/>
      <input_port name="ptr_B" type="std::shared_ptr&lt;std::string&gt;"/>
    </Action>
  </TreeNodesModel>
</root>
