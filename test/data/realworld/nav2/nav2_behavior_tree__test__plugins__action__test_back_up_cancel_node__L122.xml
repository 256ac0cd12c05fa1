      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
             <CancelBackUp name="BackUpCancel"/>
        </BehaviorTree>
      </root>
