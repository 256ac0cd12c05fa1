    <root BTCPP_format="4">
      <BehaviorTree ID="MainTree">
        <FollowPath path="{path}" controller_id="FollowPath" goal_checker_id="{goal_checker_id}" progress_checker_id="{progress_checker_id}"/>
      </BehaviorTree>
    </root>
