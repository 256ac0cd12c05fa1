      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <PersistentSequence>
            <AlwaysSuccess/>
          </PersistentSequence>
        </BehaviorTree>
      </root>
