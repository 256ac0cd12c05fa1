<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GoToGallery">
      <input_port name="gallery" type="std::string"/>
    </Action>
    <Condition ID="MotionDetected">
      <input_port name="gallery" type="std::string"/>
    </Condition>
    <Action ID="CapturePhoto">
      <input_port name="gallery" type="std::string"/>
    </Action>
    <Action ID="AlertDesk">
      <input_port name="message" type="std::string"/>
    </Action>
    <Action ID="LogStatus">
      <input_port name="gallery" type="std::string"/>
      <input_port name="status" type="std::string"/>
    </Action>
    <Action ID="DockCharger"/>
    <Action ID="ToggleLights">
      <input_port name="on" type="bool"/>
    </Action>
  </TreeNodesModel>
</root>
