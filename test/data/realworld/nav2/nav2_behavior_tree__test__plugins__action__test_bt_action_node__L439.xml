      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <Fibonacci order="2" error_code_id="{fibonacci_error_code}" />
        </BehaviorTree>
      </root>
