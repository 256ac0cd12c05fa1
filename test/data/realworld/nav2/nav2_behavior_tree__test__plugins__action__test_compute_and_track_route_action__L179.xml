      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ComputeAndTrackRoute goal_id="10" start_id="20" execution_duration="{execution_duration}"/>
        </BehaviorTree>
      </root>
