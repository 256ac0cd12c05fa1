      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
          <ConcatenatePaths input_path1="{path1}" input_path2="{path2}" output_path="{concat_path}"/>
        </BehaviorTree>
      </root>
