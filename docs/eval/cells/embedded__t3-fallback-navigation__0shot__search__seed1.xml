<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <ReactiveFallback>
        <ReactiveFallback>
          <Sequence>
            <MoveTo x="0" y="0"/>
            <CheckReachable x="0" y="0"/>
          </Sequence>
          <Continue/>
        </ReactiveFallback>
        <ReactiveFallback>
          <ReactiveFallback>
            <ReactiveFallback>
              <MoveTo x="2" y="3"/>
             </ReactiveFallback>
            <CheckReachable x="2" y="3"/>
          </ReactiveFallback>
          <Continue/>
        </ReactiveFallback>
      </ReactiveFallback>
      <ReactiveFallback>
        <ReactiveFallback>
          <Sequence>
            <MoveTo x="4" y="7"/>
            <CheckReachable x="4" y="7"/>
          </Sequence>
          <Continue/>
        </ReactiveFallback>
      </ReactiveFallback>
        <ReactiveFallback>
          <ReactiveFallback>
            <ReactiveFallback>
              <MoveTo x="5" y="11"/>
            <CheckReachable x="5" y="11"/>
        </ReactiveFallback>
      </ReactiveFallback>
    </ReactiveFallback>
  </Sequence>
</BehaviorTree>
</root>