<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence>
        <MoveTo x="1" y="2"/>
        <CheckReachable x="5" y="3"/>
      </Sequence>
      <Continue/>
    </Fallback>
  </BehaviorTree>
</root>