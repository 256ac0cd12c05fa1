<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="MoveTo">
      <input_port name="x" required="true" type="double">goal x in metres (world frame)</input_port>
      <input_port name="y" required="true" type="double">goal y in metres (world frame)</input_port>
      <description>Drive the mobile base to (x, y): plans a path around known obstacles and follows it with wheel velocities. SUCCESS within 0.35 m of the goal; FAILURE when the goal is unreachable or the base stalls.</description>
    </Action>
    <Condition ID="CheckReachable">
      <input_port name="x" required="true" type="double">x of the location to check, metres</input_port>
      <input_port name="y" required="true" type="double">y of the location to check, metres</input_port>
      <description>SUCCESS when a collision-free path from the robot to (x, y) exists in the current map, FAILURE when the location is unreachable (for example blocked by an obstacle).</description>
    </Condition>
    <Action ID="Continue">
      <description>Give up on the current location and carry on with the next one (always SUCCESS; the skip is logged).</description>
    </Action>
  </TreeNodesModel>
</root>
