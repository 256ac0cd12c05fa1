<root BTCPP_format="4" main_tree_to_execute="Mission">
  <!-- Generate: take off, hover in place for 5 seconds, then land -->
  <BehaviorTree ID="Mission">
    <AlwaysSuccess/>
  </BehaviorTree>
</root>
