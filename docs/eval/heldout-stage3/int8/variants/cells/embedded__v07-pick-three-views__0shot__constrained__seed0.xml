<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <Sequence>
          <PerformObservation/>
          <EstimateGrasp/>
        </Sequence>
      </Fallback>
      <Pick/>
      <MoveToDropPosition/>
      <MoveToRestPosition/>
    </Sequence>
  </BehaviorTree>
</root>