      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
            <Spin server_name="spin"/>
        </BehaviorTree>
      </root>
