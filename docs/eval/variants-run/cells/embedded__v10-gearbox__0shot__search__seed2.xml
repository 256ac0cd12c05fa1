<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Drop to="Home"/>
      <Drop to="Cell 1"/>
      <Pick from="Gear" item="Press"/>
      <EmptyTray/>
      <MoveTo location="Cell 2"/>
      <Pick from="Housing" item="Press"/>
      <EmptyTray/>
      <MoveTo location="Bench"/>
      <MoveTo location="Gear"/>
      <MoveTo location="Housing"/>
      <ActivateProcess/>
      <Pick from="Bench" item="Press"/>
      <Drop to="Home"/>
      <EmptyTray/>
      <EmptyTray/>
    </Sequence>
  </BehaviorTree>
</root>