<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Sequence>
        <Sleep msec="5000"/>
        <Sequence>
          <Pick/>
          <MoveToDropPosition/>
          <Drop/>
          <MoveToRestPosition/>
      </Sequence>
      <Sequence>
        <Sleep msec="5000"/>
        <Sequence>
          <Pick/>
          <MoveToRestPosition/>
        </Sequence>
      </Sequence>
    </Sequence>
  </Sequence>
</BehaviorTree></root>