<root main_tree_to_execute = "MainTree" BTCPP_format="4" >
    <BehaviorTree ID="MainTree">
    </BehaviorTree>
</root>