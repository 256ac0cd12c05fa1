<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <Sequence>
          <MoveToNewConfiguration/>
          <CheckForTarget/>
        </Sequence>
        <ApproachTarget/>
      </Fallback>
      <RetryUntilSuccessful num_attempts="8">
        <Sequence>
          <MoveToNewConfiguration/>
          <ApproachTarget/>
        </Sequence>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>
</root>