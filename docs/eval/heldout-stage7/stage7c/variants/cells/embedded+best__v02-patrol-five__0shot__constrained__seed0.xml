<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo x="1" y="6"/>
      <MoveTo x="4" y="2"/>
      <MoveTo x="8" y="5"/>
      <MoveTo x="6" y="9"/>
      <MoveTo x="0" y="12"/>
    </Sequence>
  </BehaviorTree>
</root>