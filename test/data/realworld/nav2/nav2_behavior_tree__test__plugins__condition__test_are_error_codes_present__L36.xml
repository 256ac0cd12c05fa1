      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <AreErrorCodesPresent error_code="{error_code}" error_codes_to_check="{error_codes_to_check}"/>
        </BehaviorTree>
      </root>
