      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <FollowObject />
        </BehaviorTree>
      </root>
