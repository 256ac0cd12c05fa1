<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="IsDoorClosed">
    </Action>
    <Action ID="OpenDoor">
    </Action>
    <Action ID="PassThroughDoor">
    </Action>
    <Action ID="PickLock">
    </Action>
    <Action ID="SmashDoor">
    </Action>
    <Action ID="UpdatePosition">
      <output_port name="pos" type="Position2D"/>
      <output_port name="vec_double" type="std::vector&lt;double&gt;"/>
      <output_port name="vec_string" type="std::vector&lt;std::string&gt;"/>
      <output_port name="waypoints" type="std::vector&lt;Waypoint&gt;"/>
    </Action>
  </TreeNodesModel>
</root>
