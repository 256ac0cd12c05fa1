      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <WouldARouteRecoveryHelp error_code="{error_code}"/>
        </BehaviorTree>
      </root>
