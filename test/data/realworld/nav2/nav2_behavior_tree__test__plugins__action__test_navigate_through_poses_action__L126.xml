      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <NavigateThroughPoses goals="{goals}" />
        </BehaviorTree>
      </root>
