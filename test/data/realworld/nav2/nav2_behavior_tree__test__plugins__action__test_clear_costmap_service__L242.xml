      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ClearCostmapExceptRegion service_name="clear_costmap_except_region"/>
        </BehaviorTree>
      </root>
