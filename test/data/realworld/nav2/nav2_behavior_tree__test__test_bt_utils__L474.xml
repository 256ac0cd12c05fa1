      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <WaypointStatusVectorPort test="0;1;0;map;1.0;2.0;3.0;4.0;5.0;6.0;7.0;8;error;9;10;0;odom;11.0;12.0;13.0;14.0;15.0;16.0;17.0;18;msg" />
        </BehaviorTree>
      </root>
