      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <SmootherSelector selected_smoother="{selected_smoother}" default_smoother="GridBased"/>
        </BehaviorTree>
      </root>
