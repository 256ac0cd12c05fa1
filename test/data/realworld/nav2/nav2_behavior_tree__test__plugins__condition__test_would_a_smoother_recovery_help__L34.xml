      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <WouldASmootherRecoveryHelp error_code="{error_code}"/>
        </BehaviorTree>
      </root>
