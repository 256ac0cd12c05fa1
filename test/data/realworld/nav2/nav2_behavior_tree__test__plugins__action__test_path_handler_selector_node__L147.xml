      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <PathHandlerSelector selected_path_handler="{selected_path_handler}" default_path_handler="GridBased"/>
        </BehaviorTree>
      </root>
