      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ValidatePath />
        </BehaviorTree>
      </root>
