<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Condition ID="IsDoorClosed">
    </Condition>
    <Action ID="OpenDoor">
    </Action>
    <Action ID="PassThroughDoor">
    </Action>
    <Action ID="PickLock">
    </Action>
    <Condition ID="SmashDoor">
    </Condition>
    <Action ID="UpdatePosition">
      <output_port name="pos" type="Position2D"/>
      <output_port name="vec_double" type="std::vector&lt;double&gt;"/>
      <output_port name="vec_string" type="std::vector&lt;std::string&gt;"/>
      <output_port name="waypoints" type="std::vector&lt;Waypoint&gt;"/>
    </Action>
  </TreeNodesModel>
</root>
