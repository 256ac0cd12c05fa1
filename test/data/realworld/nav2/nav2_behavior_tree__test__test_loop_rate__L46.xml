<root BTCPP_format="4">
           <BehaviorTree ID="MainTree">
             <DummyAction/>
           </BehaviorTree>
         </root>
