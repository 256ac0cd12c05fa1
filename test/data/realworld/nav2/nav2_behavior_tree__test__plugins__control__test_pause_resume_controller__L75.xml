      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <PauseResumeController
            pause_service_name="pause"
            resume_service_name="resume">
          </PauseResumeController>
        </BehaviorTree>
      </root>
