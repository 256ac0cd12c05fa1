      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <ControllerSelector selected_controller="{selected_controller}" default_controller="GridBased"/>
        </BehaviorTree>
      </root>
