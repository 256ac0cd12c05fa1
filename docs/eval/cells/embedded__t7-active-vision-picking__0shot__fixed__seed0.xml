<root main_tree_to_execute = "MainTree" BTCPP_format="4" >
    <BehaviorTree ID="MainTree">
        <Sequence>
            <Sequence>
                <Sequence>
                    <Pick/>
                    <MoveToDropPosition/>
                    <MoveToRestPosition/>
                </Sequence>
                <Sequence>
                    <MoveToDropPosition/>
                    <MoveToRestPosition/>
                </Sequence>
            </Sequence>
            <Sequence>
                <MoveToDropPosition/>
                <MoveToRestPosition/>
            </Sequence>
        </Sequence>
    </BehaviorTree>
</root>