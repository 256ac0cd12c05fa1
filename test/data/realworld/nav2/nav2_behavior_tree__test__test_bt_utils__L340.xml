      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <PathPortTest test="0;map;0;map;1.0;2.0;3.0;4.0;5.0;6.0;" />
        </BehaviorTree>
      </root>
