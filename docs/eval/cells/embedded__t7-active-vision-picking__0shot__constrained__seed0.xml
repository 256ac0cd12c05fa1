<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Sequence>
        <Sequence>
          <Pick/>
          <MoveToDropPosition/>
        </Sequence>
        <Sequence>
          <MoveToRestPosition/>
          <MoveToDropPosition/>
        </Sequence>
      </Sequence>
      <Sequence>
        <MoveToRestPosition/>
        <MoveToDropPosition/>
      </Sequence>
    </Sequence>
  </BehaviorTree>
</root>