<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Sequence>
        <CheckForTarget/>
        <ApproachTarget/>
      </Sequence>
      <Sequence>
        <MoveToNewConfiguration/>
        <CheckForTarget/>
      </Sequence>
    </Sequence>
  </BehaviorTree>
</root>