<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo location="Station A"/>
      <Pick from="station" item="Component A"/>
      <Pick from="tray" item="Component A"/>
      <Drop to="tray"/>
      <MoveTo location="Station C"/>
      <Pick from="tray" item="Component A"/>
      <Drop to="station"/>
      <MoveTo location="Parking"/>
      <Pick from="tray" item="Finished product"/>
      <Drop to="tray"/>
      <MoveTo location="Parking"/>
      <Pick from="tray" item="Finished product"/>
      </Sequence>
        </BehaviorTree>
          </root>