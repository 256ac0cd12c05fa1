<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <PressButton label="Load"/>
      <PressButton label="Heat"/>
      <RetryUntilSuccessful num_attempts="-1">
        <EvaluateProcessing/>
      </RetryUntilSuccessful>
      <PressButton label="Unload"/>
    </Sequence>
  </BehaviorTree>
</root>