<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <ReactiveSequence>
          <CheckReachable x="1" y="2"/>
          <MoveTo x="5" y="3"/>
        </ReactiveSequence>
        <RetryUntilSuccessful num_attempts="-1">
          <Continue/>
        </RetryUntilSuccessful>
      </Fallback>
      <Fallback>
        <ReactiveSequence>
          <CheckReachable x="2" y="7"/>
          <MoveTo x="1" y="2"/>
        </ReactiveSequence>
        <RetryUntilSuccessful num_attempts="-1">
          <Sequence>
            <MoveTo x="5" y="3"/>
          </Sequence>
        </RetryUntilSuccessful>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>