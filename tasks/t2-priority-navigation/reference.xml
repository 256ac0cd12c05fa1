<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <!-- readings above 15 first: (2,3) reads 20, (5,11) reads 27 -->
      <MoveTo x="2" y="3"/>
      <MoveTo x="5" y="11"/>
      <MoveTo x="0" y="0"/>
      <MoveTo x="4" y="7"/>
    </Sequence>
  </BehaviorTree>
</root>
