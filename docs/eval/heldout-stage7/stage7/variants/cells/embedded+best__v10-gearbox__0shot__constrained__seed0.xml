<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Sequence>
        <MoveTo location="Cell 1"/>
        <Pick from="station" item="Gear"/>
      </Sequence>
      <Sequence>
        <Drop to="tray"/>
        <Pick from="station" item="Housing"/>
      </Sequence>
      <Sequence>
        <Drop to="tray"/>
        <Pick from="station" item="Gear"/>
      </Sequence>
      <Sequence>
        <Drop to="tray"/>
        <Pick from="tray" item="Housing"/>
      </Sequence>
      <Sequence>
        <Drop to="home"/>
        <EmptyTray/>
      </Sequence>
    <Sequence>
      <ActivateProcess/>
      <EmptyTray/>
    </Sequence>
  </Sequence>
</BehaviorTree></root>