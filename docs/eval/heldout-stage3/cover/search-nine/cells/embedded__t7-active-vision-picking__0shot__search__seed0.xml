<root BTCPP_format="4" main_tree_to_execute="MainTree">
   <BehaviorTree ID="MainTree">
      <Sequence name="localize manifestual higBDAPhipv" >
	   <Repeat num_cycles="5">
     		       <Sequence>
        <Fallback name="-animate relaxing each skid in d"                          
            >                        <IfThenElse>       
                   <AlwaysSuccess                               />                       
         		   <EstimateGrasp/>                        
     	    		   <Pick/>                                      
	</IfThenElse> 


							     <Sequence>
                                 	<PerformObservation/>                        




						     <PerformObservation/>
                                  	<Pick/>														            


			      <Drop/>                                    			<EstimateGrasp/><Pick/>												









        							<Drop/>                                      
 </Sequence>                           							


<RetryUntilSuccessful num_attempts="5"> 




      																			<MoveToRestPosition/>











                        		</RetryUntilSuccessful> </Fallback> </Sequence>         															               </Repeat>		 <MoveToDropPosition/>                   









      <PerformObservation/>             











			    <Timeout msec="5">       




        <ForceFailure>											<Fallback name="_downloadMaxBatisSequenceEnabled">         




<AlwaysSuccess/>                          								      <RetryUntilSuccessful num_attempts="-1">									<EstimateGrasp                            												/>	                                 		
 		</RetryUntilSuccessful>
                   <Repeat num_cycles="-1"><AlwaysSuccess />                
             	       </Repeat>		       					



                  	  <MoveToRestPosition/>																															    


</Fallback>                        						          </ForceFailure>                                				  </Timeout> </Sequence>                           			</BehaviorTree> 


                     </root>