<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PointPort">
      <input_port name="test" type="geometry_msgs::msg::Point"/>
    </Action>
  </TreeNodesModel>
</root>
