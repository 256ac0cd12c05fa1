      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ComputePathToPose goal="{goal}" start="{start}" path="{path}" planner_id="GridBased"/>
        </BehaviorTree>
      </root>
