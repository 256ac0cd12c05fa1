      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ComputePathThroughPoses goals="{goals}" path="{path}" planner_id="GridBased"/>
        </BehaviorTree>
      </root>
