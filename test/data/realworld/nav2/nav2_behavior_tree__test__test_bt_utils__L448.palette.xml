<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="WaypointStatusVectorPort">
      <input_port name="test" type="std::vector&lt;nav2_msgs::msg::WaypointStatus&gt;"/>
    </Action>
  </TreeNodesModel>
</root>
