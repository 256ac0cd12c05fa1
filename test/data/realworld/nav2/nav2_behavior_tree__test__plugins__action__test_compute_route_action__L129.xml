      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ComputeRoute start_id="7" goal_id="2" path="{path}" route="{route}" planning_time="{planning_time}"/>
        </BehaviorTree>
      </root>
