      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <FollowObject pose_topic="test_topic" max_duration="20.0" tracked_frame="test_frame"/>
        </BehaviorTree>
      </root>
