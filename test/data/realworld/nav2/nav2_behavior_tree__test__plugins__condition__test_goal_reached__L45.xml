      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <GoalReached goal="{goal}" robot_base_frame="base_link"/>
        </BehaviorTree>
      </root>
