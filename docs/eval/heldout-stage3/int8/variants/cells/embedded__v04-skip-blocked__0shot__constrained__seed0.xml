<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo x="2" y="7"/>
      <Continue/>
      <MoveTo x="2" y="7"/>
      <Continue/>
      <MoveTo x="5" y="3"/>
      <Continue/>
      <MoveTo x="2" y="7"/>
      <Continue/>
    </Sequence>
  </BehaviorTree>
</root>