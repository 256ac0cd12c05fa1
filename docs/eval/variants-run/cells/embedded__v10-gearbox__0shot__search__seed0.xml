<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo location="Cell 1"/>
      <Pick from="mobile" item="Gear"/>
      <Drop to="tray"/>
      <MoveTo location="Cell 2"/>
      <Pick from="mobile" item="Housing"/>
      <Drop to="tray"/>
      <MoveTo location="Bench"/>
      <Pick from="mobile" item="Gear"/>
      <Drop to="tray"/>
      <MoveTo location="Home"/>
    </Sequence>
  </BehaviorTree>
</root>