      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <AssistedTeleop is_recovery="true"/>
        </BehaviorTree>
      </root>
