<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo location="Station A"/>
      <Pick from="station" item="Component A"/>
      <Drop to="station"/>
      <ActivateProcess/>
      <MoveTo location="Station B"/>
      <Pick from="station" item="Component B"/>
    </Sequence>
  </BehaviorTree>
</root>