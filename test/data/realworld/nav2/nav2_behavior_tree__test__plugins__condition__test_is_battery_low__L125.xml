      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <IsBatteryLow min_battery="5.0" battery_topic="/battery_status" is_voltage="true"/>
        </BehaviorTree>
      </root>
