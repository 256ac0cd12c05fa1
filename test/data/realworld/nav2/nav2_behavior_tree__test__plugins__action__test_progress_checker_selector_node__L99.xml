      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <ProgressCheckerSelector selected_progress_checker="{selected_progress_checker}" default_progress_checker="SimpleProgressCheck" topic_name="progress_checker_selector_custom_topic_name"/>
        </BehaviorTree>
      </root>
