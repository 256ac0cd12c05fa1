<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <RetryUntilSuccessful num_attempts="3">
          <Sequence>
            <PerformObservation/>
            <EstimateGrasp/>
          </Sequence>
        </RetryUntilSuccessful>
        <ForceFailure>
          <MoveToRestPosition/>
        </ForceFailure>
      </Fallback>
      <Pick/>
      <MoveToDropPosition/>
      <Drop/>
      <MoveToRestPosition/>
    </Sequence>
  </BehaviorTree>
</root>