<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence>
        <MoveTo location="Station A"/>
        <Pick from="station" item="Component A"/>
        <Drop to="station"/>
        <Drop to="station"/>
        <Pick from="station" item="Component B"/>
        <Drop to="station"/>
        <Pick from="station" item="Component B"/>
        <Drop to="station"/>
        <Pick from="station" item="Station C"/>
        <Drop to="station"/>
        <Pick from="station" item="Component A"/>
        <Drop to="station"/>
        <Pick from="station" item="Component B"/>
        <Drop to="station"/>
        <Pick from="station" item="Station D"/>
        <Drop to="station"/>
        <ActivateProcess/>
        <MoveTo location="Station C"/>
        <Drop to="station"/>
        <Pick from="station" item="Finished product"/>
        <Drop to="station"/>
        <Pick from="station" item="Finished product"/>
        <Drop to="parking position"/>
        <EmptyTray/>
      </Sequence>
      <Sequence>
        <MoveTo location="Station D"/>
        <ActivateProcess/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>