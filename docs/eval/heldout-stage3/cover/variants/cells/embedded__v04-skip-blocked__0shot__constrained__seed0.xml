<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <CheckReachable x="1" y="2"/>
        <MoveTo x="1" y="2"/>
      </Fallback>
      <Continue/>
    </Sequence>
  </BehaviorTree>
</root>