      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ClearCostmapAroundRobot service_name="clear_costmap_around_robot"
              reset_distance="1.5" plugins="obstacle_layer;voxel_layer"/>
        </BehaviorTree>
      </root>
