<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="PressButton">
      <input_port name="label" required="true" type="std::string">label of the button to press, e.g. "Load"</input_port>
      <description>Press the button with this label on the control panel with the gripper. FAILURE when no button has that label.</description>
    </Action>
    <Action ID="EvaluateProcessing">
      <description>Look at the material with the camera and judge whether processing is complete: SUCCESS when complete, FAILURE when not (yet).</description>
    </Action>
  </TreeNodesModel>
</root>
