<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo x="0" y="0"/>
      <ActivateManipulator/>
      <MoveTo x="2" y="3"/>
      <ActivateManipulator/>
      <MoveTo x="4" y="7"/>
      <ActivateManipulator/>
      <MoveTo x="5" y="11"/>
      <ActivateManipulator/>
    </Sequence>
  </BehaviorTree>
</root>