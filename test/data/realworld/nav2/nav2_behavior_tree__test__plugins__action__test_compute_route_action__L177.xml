      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ComputeRoute goal="{goal}" start="{start}" use_poses="true" use_start="true" path="{path}" route="{route}" planning_time="{planning_time}"/>
        </BehaviorTree>
      </root>
