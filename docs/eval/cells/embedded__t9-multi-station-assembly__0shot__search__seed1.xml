<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence>
        <MoveTo location="Station A"/>
        <Pick from="station" item="Component A"/>
        <Pick from="station" item="Component B"/>
        <Pick from="station" item="Component B"/>
        <Pick from="station" item="Component B"/>
        <MoveTo location="Station C"/>
        <Drop to="station"/>
        <Pick from="station" item="Component A"/>
        <Pick from="station" item="Component B"/>
        <Pick from="station" item="Component B"/>
        <MoveTo location="Station D"/>
        <ActivateProcess/>
      </Sequence>
      <Sequence>
        <MoveTo location="Station C"/>
        <Drop to="station"/>
        <Pick from="tray" item="Finished product"/>
        <Pick from="tray" item="Finished product"/>
        <MoveTo location="Parking"/>
        <EmptyTray/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>