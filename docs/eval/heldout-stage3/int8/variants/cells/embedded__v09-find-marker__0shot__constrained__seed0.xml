<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <ApproachTarget/>
      <RetryUntilSuccessful num_attempts="8">
        <Sequence>
          <CheckForTarget/>
          <ApproachTarget/>
        </Sequence>
      </RetryUntilSuccessful>
      <Fallback>
        <ApproachTarget/>
        <RetryUntilSuccessful num_attempts="8">
          <Sequence>
            <CheckForTarget/>
            <ApproachTarget/>
          </Sequence>
        </RetryUntilSuccessful>
        <Fallback>
          <ApproachTarget/>
        </Fallback>
      </Fallback>
    <Sequence>
      <ApproachTarget/>
      <RetryUntilSuccessful num_attempts="8">
        <Sequence>
          <CheckForTarget/>
          <ApproachTarget/>
        </Sequence>
      </RetryUntilSuccessful>
      <Fallback>
        <ApproachTarget/>
        <RetryUntilSuccessful num_attempts="8">
          <Sequence>
            <CheckForTarget/>
            <ApproachTarget/>
        </Sequence>
      </RetryUntilSuccessful>
    </Fallback>
  </Sequence>
</Sequence>
  </BehaviorTree>
    </root>