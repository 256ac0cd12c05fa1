      <root main_tree_to_execute = "MainTree" >
        <BehaviorTree ID="MainTree">
            <UndockRobot dock_type="dock1"/>
        </BehaviorTree>
      </root>
