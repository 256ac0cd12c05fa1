<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <ReactiveSequence>
          <CheckReachable x="1" y="2"/>
          <MoveTo x="1" y="2"/>
        </ReactiveSequence>
        <Continue/>
      </Fallback>
      <Fallback>
        <ReactiveSequence>
          <CheckReachable x="5" y="3"/>
          <MoveTo x="5" y="3"/>
        </ReactiveSequence>
        <Continue/>
      </Fallback>
      <Fallback>
        <ReactiveSequence>
          <CheckReachable x="2" y="7"/>
          <MoveTo x="2" y="7"/>
        </ReactiveSequence>
        <Continue/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>