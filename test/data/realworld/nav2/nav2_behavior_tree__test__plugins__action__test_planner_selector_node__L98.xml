      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <PlannerSelector selected_planner="{selected_planner}" default_planner="GridBased" topic_name="planner_selector_custom_topic_name"/>
        </BehaviorTree>
      </root>
