def v4(body: str, attrs: str = ' main_tree_to_execute="Main"') -> str:
    """A v4 document with one tree called Main around body."""
    return f'<root BTCPP_format="4"{attrs}>\n  <BehaviorTree ID="Main">\n{body}\n  </BehaviorTree>\n</root>\n'
