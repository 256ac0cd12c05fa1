<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <RetryUntilSuccessful num_attempts="-1">
        <Sequence>
          <MoveToNewConfiguration/>
          <CheckForTarget/>
        </Sequence>
      </RetryUntilSuccessful>
      <ApproachTarget/>
    </Sequence>
  </BehaviorTree>
</root>