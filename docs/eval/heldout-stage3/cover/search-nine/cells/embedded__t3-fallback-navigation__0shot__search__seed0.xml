<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence>
        <MoveTo x="0" y="0"/>
        <CheckReachable x="2" y="3"/>
        <Continue/>
      </Sequence>
      <MoveTo x="4" y="7"/>
      <CheckReachable x="5" y="11"/>
    </Fallback>
  </BehaviorTree>
</root>