      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <IsGoalNearby
            path="{path}"
            proximity_threshold="0.5"
            max_robot_pose_search_dist="-1"
          />
        </BehaviorTree>
      </root>
