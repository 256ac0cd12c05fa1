      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <FollowPath path="{path}" controller_id="FollowPath"
              error_code_id="{error_code}" error_msg="{error_msg}"/>
        </BehaviorTree>
      </root>
