      <root main_tree_to_execute = "MainTree" >
        <BehaviorTree ID="MainTree">
            <DockRobot use_dock_id="true" dock_id="dock1"/>
        </BehaviorTree>
      </root>
