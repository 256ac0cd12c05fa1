      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <WouldAPlannerRecoveryHelp error_code="{error_code}"/>
        </BehaviorTree>
      </root>
