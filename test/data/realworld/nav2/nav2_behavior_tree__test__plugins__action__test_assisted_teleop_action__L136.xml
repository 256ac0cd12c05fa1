      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <AssistedTeleop time_allowance="20"/>
        </BehaviorTree>
      </root>
