      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <IsWithinPathTrackingBounds max_error_left="0.5" max_error_right="0.5" max_error_heading="3.14" tracking_feedback="{tracking_feedback}"/>
        </BehaviorTree>
      </root>
