<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="RotateRotorToBlade"><input_port name="blade" type="int"/></Action>
  <Action ID="ClimbBlade"><input_port name="height_m" type="double"/></Action>
  <Condition ID="SurfaceCrackDetected"/>
  <Action ID="ApplyLeadingEdgePatch"><input_port name="patch_size_cm" type="double"/></Action>
  <Action ID="LogBladeOk"><input_port name="blade" type="int"/></Action>
</TreeNodesModel></root>
