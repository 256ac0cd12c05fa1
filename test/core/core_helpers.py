from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
DATA = REPO / "test" / "data"  # shipped copies of outside data, each folder with SOURCE.md and LICENSE
NAV2 = DATA / "nav2"
NAV2_PALETTE = NAV2 / "nav2_tree_nodes.xml"
NAV2_TREES = sorted(str(p) for p in NAV2.glob("*.xml") if p != NAV2_PALETTE)
GHZOULI_ZIP = DATA / "ghzouli" / "btcpp_final.zip"


def v4(body: str, attrs: str = ' main_tree_to_execute="Main"') -> str:
    """A v4 document with one tree called Main around body."""
    return f'<root BTCPP_format="4"{attrs}>\n  <BehaviorTree ID="Main">\n{body}\n  </BehaviorTree>\n</root>\n'
