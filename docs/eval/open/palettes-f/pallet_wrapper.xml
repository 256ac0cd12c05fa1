<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="RotateTurntable">
      <input_port name="turns" type="int"/>
    </Action>
    <Action ID="RaiseCarriage">
      <input_port name="step_m" type="double"/>
    </Action>
    <Condition ID="FilmRollEmpty"/>
    <Action ID="LoadNewRoll"/>
    <Action ID="CutFilm"/>
  </TreeNodesModel>
</root>
