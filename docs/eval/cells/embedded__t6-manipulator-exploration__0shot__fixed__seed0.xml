<root main_tree_to_execute = "MainTree" BTCPP_format="4" >
    <BehaviorTree ID="MainTree">
        <Sequence>
            <ApproachTarget/>
            <MoveToNewConfiguration/>
        </Sequence>
    </BehaviorTree>
</root>