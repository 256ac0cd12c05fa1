<root main_tree_to_execute = "MainTree" BTCPP_format="4" >
    <BehaviorTree ID="MainTree">
        <Sequence name="sequence">
            <Sequence name="moveTo" x="0" y="0"/>
            <Sequence name="check_reachable" x="2" y="3"/>
            <Sequence name="continue" x="4" y="7"/>
            <Sequence name="moveTo" x="5" y="11"/>
        </Sequence>
    </BehaviorTree>
</root>