<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Sequence>
        <ReactiveFallback>
          <ReactiveFallback>
            <ReactiveSequence>
              <CheckReachable x="0" y="0"/>
              <MoveTo x="3" y="1"/>
          </ReactiveSequence>
          <Continue/>
        </ReactiveFallback>
        <ReactiveSequence>
          <ReactiveFallback>
            <CheckReachable x="4" y="7"/>
          </ReactiveFallback>
          <MoveTo x="5" y="11"/>
        </ReactiveSequence>
      </ReactiveFallback>
      <Continue/>
    </Sequence>
  </Sequence>
</BehaviorTree>

</root>