      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ComputeAndTrackRoute goal="{goal}" start="{start}" use_poses="true" use_start="true" execution_duration="{execution_duration}"/>
        </BehaviorTree>
      </root>
