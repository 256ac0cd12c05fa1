<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PoseStampedVectorPortTest">
      <input_port name="test" type="std::vector&lt;geometry_msgs::msg::PoseStamped&gt;"/>
    </Action>
  </TreeNodesModel>
</root>
