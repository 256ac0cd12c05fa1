      <root main_tree_to_execute = "MainTree" >
        <BehaviorTree ID="MainTree">
            <DockRobot use_dock_id="false" dock_type="dock1"/>
        </BehaviorTree>
      </root>
