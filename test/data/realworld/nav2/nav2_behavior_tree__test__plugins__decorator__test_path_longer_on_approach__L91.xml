      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <PathLongerOnApproach path="{path}" prox_len="5.0" length_factor="2.0">
            <AlwaysSuccess/>
          </PathLongerOnApproach>
        </BehaviorTree>
      </root>
