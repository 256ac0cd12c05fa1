      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <TruncatePath distance="1.0" input_path="{path}" output_path="{truncated_path}"/>
        </BehaviorTree>
      </root>
