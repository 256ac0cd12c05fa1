<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="MoveTo">
      <input_port name="location" required="true" type="std::string">one of "Home", "Cell 1", "Cell 2", "Bench", "Press"</input_port>
      <description>Drive the mobile manipulator to the named location.</description>
    </Action>
    <Action ID="Pick">
      <input_port name="from" required="true" type="std::string">"station" (the station at the current location) or "tray" (the robot tray)</input_port>
      <input_port name="item" required="true" type="std::string">the item to pick, e.g. "Gear", "Housing", "Gearbox"</input_port>
      <description>Grasp the item with the arm. FAILURE when the item is not there or the grasp fails.</description>
    </Action>
    <Action ID="Drop">
      <input_port name="to" required="true" type="std::string">"station" (the station at the current location) or "tray" (the robot tray)</input_port>
      <description>Place the held item. FAILURE when nothing is held.</description>
    </Action>
    <Action ID="ActivateProcess">
      <description>Start the assembly process (at the process station); it assembles the components delivered to the assembly station into the finished product. SUCCESS when the process has finished.</description>
    </Action>
    <Action ID="EmptyTray">
      <description>Unload everything on the robot tray (and in the gripper) at the current location.</description>
    </Action>
  </TreeNodesModel>
</root>
