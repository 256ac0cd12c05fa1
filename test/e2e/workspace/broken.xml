<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="mission">
      <RetryUntilSuccesful num_attempts="3">
        <TakeOff altitude="5"/>
      </RetryUntilSuccesful>
      <FlyTo x="3" y="4"/>
      
      <Land/>
    </Sequence>
  </BehaviorTree>
</root>
