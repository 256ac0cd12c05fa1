<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <MoveTo location="Station A"/>
        <Pick from="station" item="Component A"/>
        <Drop to="station"/>
      </Fallback>
      <Fallback>
        <MoveTo location="Station B"/>
        <Pick from="tray" item="Component B"/>
        <Drop to="station"/>
      </Fallback>
      <Fallback>
        <MoveTo location="Station C"/>
        <Drop to="tray"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>