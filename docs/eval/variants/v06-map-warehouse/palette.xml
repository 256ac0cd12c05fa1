<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GenerateNextDestination">
      <description>Pick the nearest reachable frontier (the edge between mapped and unmapped space) as the next destination. FAILURE when no frontier is left.</description>
    </Action>
    <Action ID="MoveToDestination">
      <description>Drive to the destination chosen by GenerateNextDestination, mapping with the range sensor on the way. FAILURE when no destination was generated or it cannot be reached.</description>
    </Action>
    <Condition ID="CheckForExplorationComplete">
      <description>SUCCESS when at least 90% of the free area has been mapped, else FAILURE.</description>
    </Condition>
  </TreeNodesModel>
</root>
