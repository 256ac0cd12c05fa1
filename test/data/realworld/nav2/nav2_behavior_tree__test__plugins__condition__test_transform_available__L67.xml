      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <TransformAvailable child="base_link" parent="map" />
        </BehaviorTree>
      </root>
