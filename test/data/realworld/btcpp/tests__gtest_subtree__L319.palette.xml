<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ModifyPose">
      <inout_port name="pose" type="Pose2D"/>
    </Action>
  </TreeNodesModel>
</root>
