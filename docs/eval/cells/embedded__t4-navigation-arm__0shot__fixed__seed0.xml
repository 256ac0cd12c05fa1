<root main_tree_to_execute = "MainTree" BTCPP_format="4" >
    <BehaviorTree ID="MainTree">
        <Sequence name="sequence">
            <ReactiveSequence name="sequence">
                <MoveTo x="0" y="0"/>
                <MoveTo x="2" y="3"/>
                <MoveTo x="4" y="7"/>
                <MoveTo x="5" y="11"/>
            </ReactiveSequence>
        </Sequence>
    </BehaviorTree>
</root>