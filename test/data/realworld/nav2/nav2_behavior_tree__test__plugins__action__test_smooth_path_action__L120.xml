      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <SmoothPath unsmoothed_path="{unsmoothed_path}" />
        </BehaviorTree>
      </root>
