<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo x="3" y="1"/>
      <MoveTo x="6" y="4"/>
      <MoveTo x="1" y="8"/>
      <MoveTo x="7" y="10"/>
    </Sequence>
  </BehaviorTree>
</root>