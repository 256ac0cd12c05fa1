      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <Spin spin_dist="3.14" disable_collision_checks="true" />
        </BehaviorTree>
      </root>
