<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo location="Station A"/>
      <MoveTo location="Station B"/>
      <Pick from="station" item="Component A"/>
      <Drop to="station"/>
      <MoveTo location="Station B"/>
      <Pick from="station" item="Component B"/>
      <Drop to="station"/>
      <MoveTo location="Station C"/>
      <Pick from="station" item="Component B"/>
      <Drop to="station"/>
      <MoveTo location="Station D"/>
      <ActivateProcess/>
      </Sequence>
        </BehaviorTree>
          </root>