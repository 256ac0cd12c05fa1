<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="WaypointStatusPort">
      <input_port name="test" type="nav2_msgs::msg::WaypointStatus"/>
    </Action>
  </TreeNodesModel>
</root>
