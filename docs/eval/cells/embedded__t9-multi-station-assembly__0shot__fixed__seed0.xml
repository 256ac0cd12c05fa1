<root main_tree_to_execute = "MainTree" BTCPP_format="4" >
    <BehaviorTree ID="MainTree">
        <Sequence>
            <Sequence>
                <MoveTo location="Station A"/>
                <MoveTo location="Station B"/>
                <MoveTo location="Station C"/>
                <MoveTo location="Station D"/>
                <MoveTo location="Station E"/>
                <MoveTo location="Station F"/>
                <MoveTo location="Station G"/>
                <MoveTo location="Station H"/>
                <MoveTo location="Station J"/>
                <MoveTo location="Station K"/>
                <MoveTo location="Station L"/>
                <MoveTo location="Station M"/>
                <MoveTo location="Station N"/>
                <MoveTo location="Station O"/>
                <MoveTo location="Station P"/>
                <MoveTo location="Station Q"/>
                <MoveTo location="Station R"/>
                <MoveTo location="Station S"/>
                <MoveTo location="Station T"/>
                <MoveTo location="Station V"/>
            </Sequence>
        </Sequence>
    </BehaviorTree>
</root>