<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
          <MoveTo x="8" y="10"/>
      <MoveTo x="3" y="55"/>
      <Sequence>
       <MoveTo x="7" y="3"/>
       <MoveTo x="1" y="6"/>



</Sequence>
  </Sequence>

  </BehaviorTree>  
    </root>