      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <GetCurrentPose current_pose="{current_pose}"/>
        </BehaviorTree>
      </root>
