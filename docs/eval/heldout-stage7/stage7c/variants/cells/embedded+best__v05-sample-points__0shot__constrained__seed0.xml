<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo x="2" y="2"/>
      <ActivateManipulator/>
      <MoveTo x="6" y="1"/>
      <ActivateManipulator/>
      <MoveTo x="4" y="6"/>
      <ActivateManipulator/>
    </Sequence>
  </BehaviorTree>
</root>