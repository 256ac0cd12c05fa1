<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo x="7" y="1"/>
      <MoveTo x="4" y="8"/>
    </Sequence>
  </BehaviorTree>
</root>