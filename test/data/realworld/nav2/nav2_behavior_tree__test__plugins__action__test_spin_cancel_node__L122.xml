      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
             <CancelSpin name="SpinCancel"/>
        </BehaviorTree>
      </root>
