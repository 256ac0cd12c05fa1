      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <BackUp backup_dist="2" backup_speed="0.26" disable_collision_checks="true" />
        </BehaviorTree>
      </root>
