      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
             <CancelControl name="ControlCancel"/>
        </BehaviorTree>
      </root>
