      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <DriveOnHeading dist_to_travel="2" speed="0.26" disable_collision_checks="true" />
        </BehaviorTree>
      </root>
