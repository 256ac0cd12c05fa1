<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <ReactiveSequence>
          <CheckReachable x="0" y="0"/>
          <MoveTo x="0" y="0"/>
        </ReactiveSequence>
        <Continue/>
      </Fallback>
      <Fallback>
        <ReactiveSequence>
          <CheckReachable x="2" y="3"/>
          <MoveTo x="2" y="3"/>
        </ReactiveSequence>
        <Continue/>
      </Fallback>
      <Fallback>
        <ReactiveSequence>
          <CheckReachable x="4" y="7"/>
          <MoveTo x="4" y="7"/>
        </ReactiveSequence>
        <Continue/>
      </Fallback>
      <Fallback>
        <ReactiveSequence>
          <CheckReachable x="5" y="11"/>
          <MoveTo x="5" y="11"/>
        </ReactiveSequence>
        <Continue/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>