      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <GoalUpdater input_goal="{goal}" input_goals="{goals}" output_goal="{updated_goal}" output_goals="{updated_goals}">
            <AlwaysSuccess/>
          </GoalUpdater>
        </BehaviorTree>
      </root>
