<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo x="2" y="1"/>
      <MoveTo x="7" y="4"/>
      <MoveTo x="3" y="10"/>
    </Sequence>
  </BehaviorTree>
</root>