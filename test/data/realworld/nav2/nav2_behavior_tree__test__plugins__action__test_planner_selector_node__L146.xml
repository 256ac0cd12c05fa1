      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <PlannerSelector selected_planner="{selected_planner}" default_planner="GridBased"/>
        </BehaviorTree>
      </root>
