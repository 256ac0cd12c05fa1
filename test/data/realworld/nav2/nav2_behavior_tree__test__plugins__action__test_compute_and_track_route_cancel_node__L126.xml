      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
             <CancelComputeAndTrackRoute name="ComputeAndTrackRouteCancel"/>
        </BehaviorTree>
      </root>
