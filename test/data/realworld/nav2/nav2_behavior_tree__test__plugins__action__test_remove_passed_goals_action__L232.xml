      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <RemovePassedGoals radius="0.5" input_goals="{goals}" output_goals="{goals}"
                             input_waypoint_statuses="{waypoint_statuses}"
                             output_waypoint_statuses="{waypoint_statuses}"/>
        </BehaviorTree>
      </root>
