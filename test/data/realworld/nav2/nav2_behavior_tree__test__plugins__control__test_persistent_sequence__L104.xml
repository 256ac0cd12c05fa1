      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <PersistentSequence current_child_idx="{seq_child_idx}">
            <DummyNode/>
            <DummyNode/>
            <DummyNode/>
          </PersistentSequence>
        </BehaviorTree>
      </root>
