      <root main_tree_to_execute = "MainTree" >
        <BehaviorTree ID="MainTree">
            <FollowObject pose_topic="test_topic"/>
        </BehaviorTree>
      </root>
