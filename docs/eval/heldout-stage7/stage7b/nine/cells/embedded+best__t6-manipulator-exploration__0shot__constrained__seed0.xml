<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <Sequence>
          <CheckForTarget/>
          <ApproachTarget/>
        </Sequence>
        <MoveToNewConfiguration/>
      </Fallback>
      <CheckForTarget/>
    </Sequence>
  </BehaviorTree>
</root>