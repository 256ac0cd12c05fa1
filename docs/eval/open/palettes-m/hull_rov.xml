<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="RovSetLights"><input_port name="level_percent" type="int"/><input_port name="strobe" type="bool"/></Action>
  <Action ID="RovDive"><input_port name="depth_m" type="double"/></Action>
  <Action ID="RovSweepNextSection"><input_port name="speed_mps" type="double"/></Action>
  <Action ID="RovReacquireHull"/>
  <Condition ID="RovHullCoverageAtLeast"><input_port name="percent" type="double"/></Condition>
  <Condition ID="RovTetherTensionBelow"><input_port name="max_newtons" type="double"/></Condition>
  <Action ID="RovSurface"><input_port name="ascent_rate_mps" type="double"/></Action>
  <Action ID="RovUploadLog"><input_port name="vessel" type="std::string"/></Action>
  <Condition ID="RovLeakDetected"/>
</TreeNodesModel></root>
