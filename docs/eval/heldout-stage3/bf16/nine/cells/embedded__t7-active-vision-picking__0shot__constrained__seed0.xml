<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence>
        <ForceSuccess>
          <PerformObservation/>
        </ForceSuccess>
        <EstimateGrasp/>
        <Pick/>
        <MoveToRestPosition/>
      </Sequence>
      <ForceSuccess>
        <MoveToDropPosition/>
        </ForceSuccess>
      </Fallback>
    </BehaviorTree>
  </root>