      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <IsGoalNearby
            path="{path}"
            proximity_threshold="0.5"
          />
        </BehaviorTree>
      </root>
