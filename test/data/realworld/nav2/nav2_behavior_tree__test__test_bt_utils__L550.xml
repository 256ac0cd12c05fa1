      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ParamPort test="1"/>
        </BehaviorTree>
      </root>
