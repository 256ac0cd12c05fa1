<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence>
        <PerformObservation/>
        <EstimateGrasp/>
        <MoveToRestPosition/>
      </Sequence>
      <ForceSuccess>
        <Pick/>
        </ForceSuccess>
      </Fallback>
    </BehaviorTree>
  </root>