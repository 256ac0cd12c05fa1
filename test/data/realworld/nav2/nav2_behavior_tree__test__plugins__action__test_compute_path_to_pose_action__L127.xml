      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ComputePathToPose goal="{goal}" path="{path}" planner_id="GridBased"/>
        </BehaviorTree>
      </root>
