<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="MoveTo">
      <input_port name="x" required="true" type="double">goal x in metres (world frame)</input_port>
      <input_port name="y" required="true" type="double">goal y in metres (world frame)</input_port>
      <description>Drive the mobile base to (x, y): plans a path around known obstacles and follows it with wheel velocities. SUCCESS within 0.35 m of the goal; FAILURE when the goal is unreachable or the base stalls.</description>
    </Action>
  </TreeNodesModel>
</root>
