      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <RemoveInCollisionGoals service_name="/global_costmap/get_cost_global_costmap"
                                  input_goals="{goals}" output_goals="{goals}"
                                  cost_threshold="253"
                                  input_waypoint_statuses="{waypoint_statuses}"
                                  output_waypoint_statuses="{waypoint_statuses}"/>
        </BehaviorTree>
      </root>
