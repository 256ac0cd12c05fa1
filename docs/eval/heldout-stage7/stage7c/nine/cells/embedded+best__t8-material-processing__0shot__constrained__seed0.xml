<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <PressButton label="Button R"/>
      <PressButton label="Button P"/>
      <RetryUntilSuccessful num_attempts="-1">
        <EvaluateProcessing/>
      </RetryUntilSuccessful>
      <PressButton label="Button C"/>
      <RetryUntilSuccessful num_attempts="-1">
        <EvaluateProcessing/>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>
</root>