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
      <MoveToRestPosition/>
    <Fallback>
      <Sequence>
        <PerformObservation/>
        <EstimateGrasp/>
        <MoveToDropPosition/>
        <Drop/>
        <MoveToRestPosition/>
      <MoveToRestPosition/>
    <Fallback>
      <Sequence>
        <MoveToRestPosition/>
        <PerformObservation/>
        <EstimateGrasp/>
        <MoveToDropPosition/>
      <MoveToRestPosition/>
    <MoveToRestPosition/>
  </Sequence>
  <Sequence>
    <PerformObservation/>
    <EstimateGrasp/>
    <MoveToRestPosition/>
  </Sequence>
</Fallback>

<Timeout msec="5000">
  <Sequence>
    <PerformObservation/>
    <EstimateGrasp/>
    <MoveToRestPosition/>
  </Sequence>
</Timeout>

<Parallel success_count="5" failure_count="1">
  <ForceSuccess>
    <PerformObservation/>
    </ForceSuccess>
  </Parallel>
</Sequence></Fallback></Fallback></BehaviorTree>
  </root>