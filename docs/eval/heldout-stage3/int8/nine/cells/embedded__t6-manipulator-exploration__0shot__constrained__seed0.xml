<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <ApproachTarget/>
      <Sequence>
        <CheckForTarget/>
        <ApproachTarget/>
      </Sequence>
    </Sequence>
  </BehaviorTree>
</root>