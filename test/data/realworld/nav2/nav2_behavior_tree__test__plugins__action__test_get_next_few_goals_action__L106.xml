      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <GetNextFewGoals input_goals="{goals}" num_goals="2" output_goals="{out}"/>
        </BehaviorTree>
      </root>
