      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
             <CancelAssistedTeleop name="AssistedTeleopCancel"/>
        </BehaviorTree>
      </root>
