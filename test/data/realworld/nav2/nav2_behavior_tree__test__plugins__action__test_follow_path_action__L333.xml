    <root BTCPP_format="4">
      <BehaviorTree ID="MainTree">
        <FollowPath path="{path}" controller_id="{controller_id}" goal_checker_id="FollowPath" progress_checker_id="{progress_checker_id}"/>
      </BehaviorTree>
    </root>
