<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <ReactiveSequence>
          <CheckForTarget/>
          <MoveToNewConfiguration/>
        </ReactiveSequence>
        <ApproachTarget/>
      </Fallback>
      <RetryUntilSuccessful num_attempts="8">
        <Sequence>
          <MoveToNewConfiguration/>
          <CheckForTarget/>
        </Sequence>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>
</root>