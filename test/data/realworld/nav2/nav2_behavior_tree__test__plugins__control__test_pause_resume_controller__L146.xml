      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <PauseResumeController
            pause_service_name="pause"
            resume_service_name="resume">
            <DummyNode/>  <!-- RESUMED -->
            <DummyNode/>  <!-- PAUSED -->
            <DummyNode/>  <!-- ON_PAUSE -->
            <DummyNode/>  <!-- ON_RESUME -->
          </PauseResumeController>
        </BehaviorTree>
      </root>
