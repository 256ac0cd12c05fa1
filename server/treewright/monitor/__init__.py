"""Live monitor and replay of BehaviorTree.CPP trees.

- ``groot2``: the Groot2 publisher's ZeroMQ protocol (request/reply on port P, breakpoints on P + 1);
- ``live``: ``Monitor``, which follows a publisher in a thread and reports events;
- ``btlog``: reading BT.CPP's FileLogger2 ``.btlog``;
- ``timeline``: the transition model all three share, and replay of a simulation ``report.json``;
- ``livetree``: the tree XML a publisher or a log carries (nodes by uid), its graph for the tree view
  and its mapping onto an open XML file.

``open_replay(path)`` reads either kind of file into a Timeline.
"""
from __future__ import annotations

from pathlib import Path

from .btlog import MAGIC, BtlogError, read_btlog
from .timeline import ReportError, Timeline, Transition, read_report


class ReplayError(ValueError):
    """A file that cannot be replayed; the message says why."""


def open_replay(path: str | Path, seed: int | None = None) -> Timeline:
    """A ``.btlog`` (by its header, whatever its name) or a Treewright simulation ``report.json``."""
    p = Path(path)
    try:
        with open(p, "rb") as fh:
            head = fh.read(len(MAGIC))
    except OSError as e:
        raise ReplayError(f"cannot read {p}: {e.strerror or e}") from None
    try:
        if head.startswith(MAGIC):
            return read_btlog(p)
        if head.lstrip()[:1] == b"{":
            return read_report(p, seed)
    except (BtlogError, ReportError) as e:
        raise ReplayError(str(e)) from None
    if p.suffix == ".btlog":
        try:
            read_btlog(p)
        except BtlogError as e:
            raise ReplayError(str(e)) from None
    raise ReplayError(f"{p} is neither a BehaviorTree.CPP FileLogger2 log (.btlog) nor a Treewright simulation "
                      "report (report.json)")


__all__ = ["open_replay", "ReplayError", "Timeline", "Transition"]
