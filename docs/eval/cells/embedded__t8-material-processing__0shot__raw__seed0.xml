<root main_tree_to_execute = "MainTree" BTCPP_format="4" >
    <BehaviorTree ID="MainTree">
        <Sequence name="Sequence">
            <Sequence name="Push Button R">
                <Sequence name="Button R"/>
                <Sequence name="Button P"/>
                <Sequence name="Button C"/>
                <Sequence name="Button P"/>
                <Sequence name="Button C"/>
            </Sequence>
            <Sequence name="Processing"/>
        </Sequence>
    </BehaviorTree>
</root>