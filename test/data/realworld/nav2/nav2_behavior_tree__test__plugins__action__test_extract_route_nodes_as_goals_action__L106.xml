      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <ExtractRouteNodesAsGoals route="{route}" goals="{goals}"/>
        </BehaviorTree>
      </root>
