      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <RemovePassedGoals radius="0.5" input_goals="{goals}" output_goals="{goals}"/>
        </BehaviorTree>
      </root>
