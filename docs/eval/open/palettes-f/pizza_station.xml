<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="StretchDough">
      <input_port name="diameter_cm" type="double"/>
    </Action>
    <Action ID="AddTopping">
      <input_port name="topping" type="std::string"/>
    </Action>
    <Action ID="SlideIntoOven"/>
    <Condition ID="PizzaIsBaked"/>
    <Action ID="CutSlices">
      <input_port name="slices" type="int"/>
    </Action>
  </TreeNodesModel>
</root>
