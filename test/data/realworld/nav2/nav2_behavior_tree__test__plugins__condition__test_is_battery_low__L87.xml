      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <IsBatteryLow min_battery="0.5" battery_topic="/battery_status"/>
        </BehaviorTree>
      </root>
