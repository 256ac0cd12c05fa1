      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <TruncatePathLocal
            distance_forward="2.0"
            distance_backward="1.0"
            transform_tolerance="0.2"
            angular_distance_weight="0.2"
            robot_base_frame="{robot_base_frame}"
            input_path="{path}"
            output_path="{truncated_path}"
            max_robot_pose_search_dist="infinity"
          />
        </BehaviorTree>
      </root>
