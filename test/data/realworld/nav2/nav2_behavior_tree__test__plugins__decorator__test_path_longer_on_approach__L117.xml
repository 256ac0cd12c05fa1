      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <PathLongerOnApproach path="{path}" prox_len="20.0" length_factor="1.0">
            <AlwaysFailure/>
          </PathLongerOnApproach>
        </BehaviorTree>
      </root>
