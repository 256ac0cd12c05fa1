      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <ControllerSelector selected_controller="{selected_controller}" default_controller="DWB" topic_name="controller_selector_custom_topic_name"/>
        </BehaviorTree>
      </root>
