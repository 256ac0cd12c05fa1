      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <GetPoseFromPath path="{path}" pose="{pose}" index="{index}" />
        </BehaviorTree>
      </root>
