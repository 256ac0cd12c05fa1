<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="setBeacon"><input_port name="on" type="bool"/></Action>
  <Action ID="lowerBlade"/>
  <Action ID="raiseBlade"/>
  <Action ID="setBladeAngle"><input_port name="degrees" type="int"/></Action>
  <Action ID="followPath"><input_port name="pathName" type="std::string"/><input_port name="speedKph" type="double"/></Action>
  <Action ID="spreadSalt"><input_port name="rateGm2" type="double"/></Action>
  <Condition ID="isObstacleAhead"><input_port name="rangeM" type="double"/></Condition>
  <Action ID="honk"><input_port name="pulses" type="int"/></Action>
  <Action ID="waitSec"><input_port name="s" type="int"/></Action>
  <Action ID="returnToGarage"/>
  <Action ID="readHydraulicPressure"><output_port name="bar" type="double"/></Action>
</TreeNodesModel></root>
