      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <GoalCheckerSelector selected_goal_checker="{selected_goal_checker}" default_goal_checker="SimpleGoalCheck" topic_name="goal_checker_selector_custom_topic_name"/>
        </BehaviorTree>
      </root>
