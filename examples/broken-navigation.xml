<?xml version="1.0"?>
<!-- A hand-written tree with the mistakes people (and models) make.
     Try "treewright check" and "treewright fix" on it with the palette of task t1-navigation. -->
<root main_tree_to_execute="Patrol">
  <BehaviorTree ID="Patrol">
    <SequenceStar name="visit all">
      <moveTo x="0" y="0"/>
      <MoveTo x="2" y="3" speed="0.5"/>
      <RetryUntilSuccesful num_attempts="3">
        <MoveTo x="4" y="7"/>
      </RetryUntilSuccesful>
      <MoveTo x="5" Y="11"/>
    </SequenceStar>
  </BehaviorTree>
</root>
