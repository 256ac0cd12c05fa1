      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <IsBatteryCharging battery_topic="/battery_status"/>
        </BehaviorTree>
      </root>
