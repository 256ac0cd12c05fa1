<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PathPortTest">
      <input_port name="test" type="nav_msgs::msg::Path"/>
    </Action>
  </TreeNodesModel>
</root>
