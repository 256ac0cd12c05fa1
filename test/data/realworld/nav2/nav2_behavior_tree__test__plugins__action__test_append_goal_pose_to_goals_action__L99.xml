      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <AppendGoalPoseToGoals input_goals="{goals}" output_goals="{goals}" goal_pose="{pose}"/>
        </BehaviorTree>
      </root>
