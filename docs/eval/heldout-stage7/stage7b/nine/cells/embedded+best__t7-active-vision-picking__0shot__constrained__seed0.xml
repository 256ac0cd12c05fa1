<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <RetryUntilSuccessful num_attempts="5">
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
    <Sequence>
      <PerformObservation/>
      <EstimateGrasp/>
    </Sequence>
  <MoveToRestPosition/>
</Sequence></BehaviorTree>
</root>