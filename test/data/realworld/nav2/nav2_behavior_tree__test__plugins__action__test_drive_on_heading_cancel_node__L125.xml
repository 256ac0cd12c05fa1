      <root BTCPP_format="4">
        <BehaviorTree ID="MainTree">
             <CancelDriveOnHeading name="CancelDriveOnHeading"/>
        </BehaviorTree>
      </root>
