<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GenerateWaypoints">
      <output_port name="waypoints" type="SharedQueue&lt;Pose2D&gt;"/>
    </Action>
    <Decorator ID="LoopPose"><inout_port name="queue"/><input_port name="if_empty" type="BT::NodeStatus"/><output_port name="value" type="Pose2D"/></Decorator>
    <Action ID="PrintNumber">
      <input_port name="value" type="double"/>
    </Action>
    <Action ID="UseWaypoint">
      <input_port name="waypoint" type="Pose2D"/>
    </Action>
  </TreeNodesModel>
</root>
