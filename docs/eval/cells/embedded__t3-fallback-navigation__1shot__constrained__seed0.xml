<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence>
        <CheckReachable x="7" y="1"/>
        <MoveTo x="7" y="1"/>
      </Sequence>
      <MoveTo x="4" y="8"/>
    </Fallback>
  </BehaviorTree>
</root>