<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
        <MoveTo x="3" y="1"/>
        <MoveTo x="6" y="4"/>
        <MoveTo x="1" y="8"/>
      <ReactiveFallback>
        <ReactiveSequence>
          <ReactiveSequence>
            <MoveTo x="7" y="10"/>
          </ReactiveSequence>
          <MoveTo x="3" y="1"/>
        </ReactiveSequence>
        <MoveTo x="8" y="7"/>
      </ReactiveFallback>
      <ReactiveFallback>
        <ReactiveSequence>
          <ReactiveSequence>
            <MoveTo x="55" y="30"/>
          </ReactiveSequence>
          <MoveTo x="3" y="6"/>
        </ReactiveSequence>
      </ReactiveFallback>
    </Sequence>
  </BehaviorTree>
</root>