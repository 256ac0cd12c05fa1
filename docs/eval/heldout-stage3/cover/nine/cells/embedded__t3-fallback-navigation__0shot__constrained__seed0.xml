<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence>
        <MoveTo x="0" y="0"/>
        <Continue/>
        <MoveTo x="2" y="3"/>
        <Continue/>
        <MoveTo x="4" y="7"/>
        <Continue/>
        <MoveTo x="5" y="11"/>
        <Continue/>
      </Sequence>
      <Sequence>
        <MoveTo x="0" y="0"/>
        <Continue/>
        <MoveTo x="2" y="3"/>
        <Continue/>
        <MoveTo x="4" y="7"/>
        <Continue/>
        <MoveTo x="5" y="11"/>
        <Continue/>
      </Sequence>
      <Sequence>
        <MoveTo x="0" y="0"/>
        <Continue/>
        <MoveTo x="2" y="3"/>
        <Continue/>
        <MoveTo x="4" y="7"/>
        <Continue/>
        <MoveTo x="5" y="11"/>
        <Continue/>
      </Sequence>
    <Fallback>
      <Sequence>
        <MoveTo x="0" y="0"/>
        <Continue/>
        <MoveTo x="2" y="3"/>
        <Continue/>
        <MoveTo x="4" y="7"/>
        <Continue/>
        <MoveTo x="5" y="11"/>
        <Continue/>
      </Sequence>
      <Sequence>
        <MoveTo x="0" y="0"/>
        <Continue/>
        <MoveTo x="2" y="3"/>
        <Continue/>
        <MoveTo x="4" y="7"/>
        <Continue/>
        <MoveTo x="5" y="11"/>
        <Continue/>
      </Sequence>
    </Fallback>
  </Fallback>
</BehaviorTree>

</root>