<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Sequence>
        <PressButton label="raw materials"/>
        <PressButton label="processing"/>
      </Sequence>
      <Sequence>
        <PressButton label="completed"/>
        <PressButton label="check status"/>
      </Sequence>
    </Sequence>
  </BehaviorTree>
</root>