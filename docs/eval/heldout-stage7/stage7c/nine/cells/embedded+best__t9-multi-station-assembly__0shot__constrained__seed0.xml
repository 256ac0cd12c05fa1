<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence>
        <MoveTo location="Station A"/>
        <Pick from="station" item="Component A"/>
        <Drop to="station"/>
        <MoveTo location="Station B"/>
        <Pick from="station" item="Component B"/>
        <Drop to="station"/>
        <MoveTo location="Station C"/>
        <Pick from="station" item="Component A"/>
        <Drop to="station"/>
        <MoveTo location="Station D"/>
        <ActivateProcess/>
        <MoveTo location="Station C"/>
        <Pick from="tray" item="Component A"/>
        <Drop to="station"/>
        <Pick from="tray" item="Component B"/>
        <Drop to="station"/>
        <MoveTo location="Station D"/>
        <ActivateProcess/>
        <MoveTo location="Station C"/>
        <Pick from="tray" item="Finished product"/>
        <Drop to="station"/>
      </Sequence>
      <Sequence>
        <MoveTo location="Parking"/>
        <EmptyTray/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>