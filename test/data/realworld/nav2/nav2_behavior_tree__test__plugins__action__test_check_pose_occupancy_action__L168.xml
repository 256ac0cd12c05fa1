      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <CheckPoseOccupancy service_name="/local_costmap/get_cost_local_costmap" pose="{pose}" cost_threshold="253"/>
        </BehaviorTree>
      </root>
