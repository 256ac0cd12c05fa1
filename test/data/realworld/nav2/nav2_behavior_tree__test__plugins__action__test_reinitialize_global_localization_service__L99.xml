      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <ReinitializeGlobalLocalization service_name="reinitialize_global_localization"/>
        </BehaviorTree>
      </root>
