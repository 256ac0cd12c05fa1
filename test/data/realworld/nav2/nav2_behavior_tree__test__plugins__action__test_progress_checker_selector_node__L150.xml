      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <ProgressCheckerSelector selected_progress_checker="{selected_progress_checker}" default_progress_checker="GridBased"/>
        </BehaviorTree>
      </root>
