    <root BTCPP_format="4">
      <BehaviorTree ID="MainTree">
        <FollowPath path="{path}" path_handler_id="{path_handler_id}" />
      </BehaviorTree>
    </root>
