      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ClearCostmapAroundPose service_name="clear_costmap_around_pose"/>
        </BehaviorTree>
      </root>
