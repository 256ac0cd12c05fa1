<!-- treewright-task: t1-navigation -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo x="0" y="0"/>
      <MoveTo x="200" y="3"/>
    </Sequence>
  </BehaviorTree>
</root>
