<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Sequence>
        <MoveTo location="Station A"/>
        <MoveTo location="Station B"/>
        <MoveTo location="Station C"/>
      </Sequence>
      <MoveTo location="Station D"/>
      <MoveTo location="Station E"/>
      <MoveTo location="Station F"/>
      <MoveTo location="Station G"/>
      <MoveTo location="Station H"/>
      <MoveTo location="Station J"/>
      <MoveTo location="Station K"/>
      <MoveTo location="Station L"/>
      <MoveTo location="Station M"/>
      <MoveTo location="Station N"/>
      <MoveTo location="Station O"/>
      </Sequence>
        </BehaviorTree>
          </root>