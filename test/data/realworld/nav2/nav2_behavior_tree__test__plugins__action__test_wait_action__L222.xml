      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <Wait wait_duration="-5.0"/>
        </BehaviorTree>
      </root>
