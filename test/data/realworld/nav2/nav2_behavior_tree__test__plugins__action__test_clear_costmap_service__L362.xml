      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ClearCostmapAroundRobot service_name="clear_costmap_around_robot"/>
        </BehaviorTree>
      </root>
