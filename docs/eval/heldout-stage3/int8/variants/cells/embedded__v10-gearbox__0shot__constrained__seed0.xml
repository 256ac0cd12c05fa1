<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence>
        <MoveTo location="Cell 1"/>
        <Pick from="cell" item="Gear"/>
        <Drop to="tray"/>
        <ActivateProcess/>
        <MoveTo location="Cell 2"/>
        <Pick from="housing" item="Gear"/>
        <Drop to="tray"/>
        <ActivateProcess/>
        <MoveTo location="Bench"  />
          <Pick from="tray" item="Housing"/>
          <Drop to="tray"/>
        </Sequence>
    </Fallback>
  </BehaviorTree>
</root>