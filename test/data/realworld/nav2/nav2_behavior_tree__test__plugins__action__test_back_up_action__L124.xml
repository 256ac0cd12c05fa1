      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <BackUp />
        </BehaviorTree>
      </root>
