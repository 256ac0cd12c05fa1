      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <GoalCheckerSelector selected_goal_checker="{selected_goal_checker}" default_goal_checker="GridBased"/>
        </BehaviorTree>
      </root>
