<root BTCPP_format="4" main_tree_to_execute="Other">
  <BehaviorTree ID="Other">
    <Fallback name="other">
      <Fail name="first"/>
      <Work name="second"/>
    </Fallback>
  </BehaviorTree>
</root>
