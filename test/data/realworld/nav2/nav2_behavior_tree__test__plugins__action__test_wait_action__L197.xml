      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <Wait />
        </BehaviorTree>
      </root>
