      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ArePosesNear ref_pose="{p1}" target_pose="{p2}" tolerance="0.5"/>
        </BehaviorTree>
      </root>
