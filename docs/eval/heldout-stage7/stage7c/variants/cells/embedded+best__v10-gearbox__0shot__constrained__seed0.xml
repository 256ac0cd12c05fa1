<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Sequence>
        <MoveTo location="Cell 1"/>
        <Pick from="station" item="Gear"/>
        <Drop to="tray"/>
      </Sequence>
      <Sequence>
        <MoveTo location="Cell 2"/>
        <Pick from="station" item="Housing"/>
        <Drop to="tray"/>
      </Sequence>
      <Sequence>
        <MoveTo location="Bench"/>
        <Pick from="tray" item="Gear"/>
        <Drop to="station"/>
      </Sequence>
      <Sequence>
        <MoveTo location="Press"/>
        <ActivateProcess/>
      </Sequence>
      <Sequence>
        <MoveTo location="Bench"/>
        <Pick from="station" item="Gear"/>
        <Drop to="tray"/>
      </Sequence>
      <Sequence>
        <MoveTo location="Home"/>
        <Pick from="tray" item="Gear"/>
        <Drop to="station"/>
      </Sequence>
    <Fallback>
      <Sequence>
        <MoveTo location="Home"/>
        <EmptyTray/>
      </Sequence>
    </Fallback>
  </Sequence>
</BehaviorTree>
</root>