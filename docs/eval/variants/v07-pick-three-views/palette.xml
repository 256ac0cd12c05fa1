<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PerformObservation">
      <description>Move the arm to the next viewpoint around the item and take a camera image of it.</description>
    </Action>
    <Action ID="EstimateGrasp">
      <description>Estimate a grasp from the latest observation. SUCCESS when a grasp is found, FAILURE when the observation does not allow one.</description>
    </Action>
    <Action ID="Pick">
      <description>Grasp the item with the estimated grasp and lift it. FAILURE without a grasp estimate or when the grasp does not hold.</description>
    </Action>
    <Action ID="MoveToDropPosition">
      <description>Move the arm above the drop tray.</description>
    </Action>
    <Action ID="Drop">
      <description>Open the gripper and release the held item.</description>
    </Action>
    <Action ID="MoveToRestPosition">
      <description>Move the arm to its resting configuration.</description>
    </Action>
  </TreeNodesModel>
</root>
