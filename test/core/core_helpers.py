import contextlib
import os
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


@contextlib.contextmanager
def fifo(path: Path):
    """A FIFO at path; afterwards a reader still waiting on it (a server that opens FIFOs) is let go and
    the path becomes a regular file, so that no later open waits either and the test always ends."""
    os.mkfifo(path)
    try:
        yield path
    finally:
        with contextlib.suppress(OSError):
            os.close(os.open(path, os.O_WRONLY | os.O_NONBLOCK))
        with contextlib.suppress(OSError):
            os.unlink(path)
            path.write_text("")
