      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <WouldAControllerRecoveryHelp error_code="{error_code}"/>
        </BehaviorTree>
      </root>
