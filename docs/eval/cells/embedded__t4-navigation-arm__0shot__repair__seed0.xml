<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <ReactiveSequence name="sequence">
        <MoveTo x="0" y="0"/>
        <MoveTo x="2" y="3"/>
      </ReactiveSequence>
      <ActivateManipulator/>
    </Sequence>
  </BehaviorTree>
</root>