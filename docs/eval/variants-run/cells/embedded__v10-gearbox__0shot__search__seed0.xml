<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Sequence>
        <MoveTo location="Cell 1"/>
        <Pick from="station" item="Gear"/>
        <Drop to="tray"/>
        <MoveTo location="Cell 2"/>
        <Pick from="station" item="Housing"/>
        <Drop to="tray"/>
        <MoveTo location="Bench"/>
        <Pick from="tray" item="Gear"/>
        <Drop to="station"/>
        <Pick from="tray" item="Housing"/>
        <Drop to="station"/>
        <MoveTo location="Press"/>
        <ActivateProcess/>
        <MoveTo location="Bench"/>
        <Pick from="station" item="Gear"/>
        <Drop to="tray"/>
        <MoveTo location="Home"/>
        <Drop to="station"/>
        <Pick from="tray" item="Gear"/>
        <Drop to="station"/>
        <Pick from="station" item="Housing"/>
         <Drop to="tray"/>
      </Sequence>
      <Sequence>
        <MoveTo location="Home"/>
        <EmptyTray/>
        <MoveTo location="Cell 1"/>
        <Pick from="station" item="Gear"/>
        <Drop to="tray"/>
        <MoveTo location="Cell 2"/>
        <Pick from="tray" item="Housing"/>
      </Sequence>
    </Sequence>
  </BehaviorTree>
</root>