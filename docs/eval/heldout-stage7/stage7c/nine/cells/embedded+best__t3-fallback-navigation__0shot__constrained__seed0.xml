<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence>
        <MoveTo x="0" y="0"/>
        <CheckReachable x="2" y="3"/>
      </Sequence>
      <Continue/>
    </Fallback>
  </BehaviorTree>
</root>