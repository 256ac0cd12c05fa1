<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <RetryUntilSuccessful num_attempts="-1">
      <Sequence>
        <GenerateNextDestination/>
        <MoveToDestination/>
        <CheckForExplorationComplete/>
      </Sequence>
    </RetryUntilSuccessful>
  </BehaviorTree>
</root>