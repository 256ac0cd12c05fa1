      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <AssistedTeleop />
        </BehaviorTree>
      </root>
