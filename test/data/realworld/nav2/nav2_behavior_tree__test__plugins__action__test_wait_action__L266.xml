      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <TestableWait error_code_id="{wait_error_code}" error_msg="{wait_error_msg}" />
        </BehaviorTree>
      </root>
