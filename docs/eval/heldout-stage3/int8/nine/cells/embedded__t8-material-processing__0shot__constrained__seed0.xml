<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <PressButton label="Button R"/>
      <PressButton label="Button P"/>
      <PressButton label="Button C"/>
      <RetryUntilSuccessful num_attempts="-1">
        <EvaluateProcessing/>
      </RetryUntilSuccessful>
      <PressButton label="Button P"/>
    </Sequence>
  </BehaviorTree>
</root>