<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo x="0" y="0"/>
      <MoveTo x="2" y="3"/>
      <MoveTo x="4" y="7"/>
      <MoveTo x="5" y="11"/>
    </Sequence>
  </BehaviorTree>
</root>