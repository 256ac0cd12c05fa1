<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GoalsArrayPortTest">
      <input_port name="test" type="nav_msgs::msg::Goals"/>
    </Action>
  </TreeNodesModel>
</root>
