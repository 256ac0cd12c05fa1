<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <Sequence>
          <PerformObservation/>
          <EstimateGrasp/>
        <Pick/>
        <MoveToRestPosition/>
      </Sequence>
      <Fallback>
        <Sequence>
          <PerformObservation/>
          <EstimateGrasp/>
        <MoveToDropPosition/>
        <MoveToRestPosition/>
      </Sequence>
    </Fallback>
  </Fallback>
</Sequence>
</BehaviorTree></root>