      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
             <CancelWait name="WaitCancel"/>
        </BehaviorTree>
      </root>
