      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <SmootherSelector selected_smoother="{selected_smoother}" default_smoother="DWB" topic_name="smoother_selector_custom_topic_name"/>
        </BehaviorTree>
      </root>
