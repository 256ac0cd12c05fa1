      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
             <CancelFollowObject name="FollowObjectCancel"/>
        </BehaviorTree>
      </root>
