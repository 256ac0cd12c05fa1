      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <FollowObject error_code_id="{follow_object_error_code}" />
        </BehaviorTree>
      </root>
