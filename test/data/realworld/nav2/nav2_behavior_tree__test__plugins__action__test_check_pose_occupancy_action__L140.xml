      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <CheckPoseOccupancy service_name="/global_costmap/get_cost_global_costmap" pose="{pose}" cost_threshold="253"/>
        </BehaviorTree>
      </root>
