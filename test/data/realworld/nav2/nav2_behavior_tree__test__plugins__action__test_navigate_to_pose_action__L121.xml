      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <NavigateToPose goal="{goal}" />
        </BehaviorTree>
      </root>
