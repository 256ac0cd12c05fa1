<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <Script code="x:=1"/>
      <Work name="w1"/>
      <SubTree ID="Sub" name="sub1"/>
      <Fallback>
        <Fail/>
        <Work/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Sequence>
      <Script code="y:=2"/>
      <Work/>
    </Sequence>
  </BehaviorTree>
</root>
