<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="MoveToNewConfiguration">
      <description>Move the arm to the next scanning configuration (the wrist camera looks at another part of the workspace); cycles through the configurations.</description>
    </Action>
    <Condition ID="CheckForTarget">
      <description>SUCCESS when the wrist camera sees the target object (segmentation of a rendered image); stores its estimated position. FAILURE otherwise.</description>
    </Condition>
    <Action ID="ApproachTarget">
      <description>Move the gripper to just above the last detected target position. FAILURE when the target has not been detected.</description>
    </Action>
  </TreeNodesModel>
</root>
