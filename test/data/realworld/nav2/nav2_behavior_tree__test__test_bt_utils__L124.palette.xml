<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="QuaternionPort">
      <input_port name="test" type="geometry_msgs::msg::Quaternion"/>
    </Action>
  </TreeNodesModel>
</root>
