"""One model of a tree's status changes, shared by the live monitor (Groot2 publisher), replay of a
BT.CPP FileLogger2 ``.btlog`` and replay of a Treewright simulation trace (``report.json``).

A ``Transition`` is one status change of one node: ``t`` (seconds from the start of the log, the
recording or the simulation), ``uid``, ``name`` (the node's name attribute, else its ID), ``status`` and
``previous`` (BT.CPP's names: IDLE RUNNING SUCCESS FAILURE SKIPPED). A ``Timeline`` is a tree and its
transitions in time order; ``state_at(t)`` is every node's status at a time cursor, with the last
result of a node gone IDLE (the faded colour of the tree view, as the Groot2 publisher reports it).
"""
from __future__ import annotations

import bisect
import json
import re
from dataclasses import dataclass, field
from pathlib import Path

from ..bt.status import COMPLETED, FAILURE, IDLE, RUNNING, SKIPPED, SUCCESS
from .livetree import LiveTree


@dataclass(frozen=True)
class Transition:
    t: float
    uid: int
    name: str
    status: str
    previous: str

    def to_dict(self) -> dict:
        return {"t": round(self.t, 6), "uid": self.uid, "name": self.name, "status": self.status,
                "previous": self.previous}

    def text(self) -> str:
        return f"{self.t:10.3f}s  [{self.uid:>3}] {self.name:<24} {self.previous:>7} -> {self.status}"


class TransitionBuilder:
    """Turns (t, uid, status) into Transitions, tracking each node's status for ``previous`` (every
    node starts IDLE unless ``initial`` says otherwise). Unknown uids raise KeyError."""

    def __init__(self, tree: LiveTree, initial: dict[int, str] | None = None):
        self.tree = tree
        self.current: dict[int, str] = {uid: IDLE for uid in tree.nodes}
        if initial:
            self.current.update({u: s for u, s in initial.items() if u in self.current})

    def add(self, t: float, uid: int, status: str) -> Transition:
        prev = self.current[uid]
        self.current[uid] = status
        return Transition(t, uid, self.tree.nodes[uid].name, status, prev)


@dataclass
class Timeline:
    tree: LiveTree
    transitions: list[Transition]
    source: str  # "btlog" | "report" | "groot2"
    start_epoch: float | None = None  # wall-clock time of t = 0 (seconds since 1970), when known
    notes: list[str] = field(default_factory=list)  # what the reader had to leave out, and why
    robot_path: list[list[float]] = field(default_factory=list)  # simulation: [t, x, y] samples

    @property
    def duration(self) -> float:
        ends = [self.transitions[-1].t] if self.transitions else [0.0]
        if self.robot_path:
            ends.append(self.robot_path[-1][0])
        return max(ends)

    def state_at(self, t: float) -> dict[int, dict]:
        """{uid: {"status", "last"}} after every transition at or before t (``last``: the result a node
        gone IDLE had, else None)."""
        k = bisect.bisect_right([x.t for x in self.transitions], t)
        out = {uid: {"status": IDLE, "last": None} for uid in self.tree.nodes}
        for x in self.transitions[:k]:
            st = out.setdefault(x.uid, {"status": IDLE, "last": None})
            if x.status == IDLE:
                st["last"] = x.previous if x.previous in COMPLETED else None
            else:
                st["last"] = None
            st["status"] = x.status
        return out

    def to_json(self) -> dict:
        """What the editor's replay view takes: the tree graph, the transitions, the robot path."""
        return {"source": self.source, "graph": self.tree.graph(), "duration": self.duration,
                "start_epoch": self.start_epoch, "notes": self.notes,
                "transitions": [x.to_dict() for x in self.transitions], "robot_path": self.robot_path}


# ---- Treewright's simulation trace ----------------------------------------------------------
class ReportError(ValueError):
    """A report.json that is not a Treewright simulation report with a trace; the message says why."""


def pick_seed(report: dict, seed: int | None = None) -> dict:
    """The seed result to replay: the one asked for, else the headline seed (the first that failed,
    else the first), as the report's path.png shows."""
    seeds = report.get("seeds")
    if not isinstance(seeds, list) or not seeds or not all(isinstance(s, dict) for s in seeds):
        raise ReportError("not a Treewright simulation report: no \"seeds\" list (write one with "
                          "`treewright simulate --report DIR`)")
    if seed is not None:
        for s in seeds:
            if s.get("seed") == seed:
                return s
        raise ReportError(f"the report has no seed {seed} (it has {', '.join(str(s.get('seed')) for s in seeds)})")
    return next((s for s in seeds if not s.get("passed")), seeds[0])


def from_report(report: dict, seed: int | None = None) -> Timeline:
    """The transitions of one seed of a simulation report, from its trace (one event per execution
    of a node: it left IDLE at ``start`` and finished, was skipped or was halted at ``end``).

    What a trace does not hold: the RUNNING of a node that finished on its first tick (start = end:
    it goes straight from IDLE to its result, as a synchronous BT.CPP node does), and the resets to
    IDLE after a result (the next execution of the node starts from that result)."""
    s = pick_seed(report, seed)
    events = s.get("trace")
    if not isinstance(events, list):
        raise ReportError(f"seed {s.get('seed')} of the report has no trace")
    events = [e for e in events if isinstance(e, dict) and isinstance(e.get("uid"), int)
              and isinstance(e.get("start"), (int, float))]
    tree = LiveTree.from_paths(events)
    # Order within one instant as BT.CPP ticks: depth first, a node's start before its children's
    # transitions and its result after them (the key of a path's indices, "end" after every
    # descendant); one node's executions in the order of the trace.
    raw: list[tuple[float, tuple, int, int, str]] = []  # (t, tree-order key, execution, uid, status)
    for k, e in enumerate(events):
        start, end, st, uid = float(e["start"]), e.get("end"), str(e.get("status") or ""), e["uid"]
        idx = _path_key(str(e.get("path") or ""))
        pre, post = idx, idx + (_END,)
        if st == SKIPPED:
            raw.append((start, pre, k, uid, SKIPPED))
        elif e.get("halted"):
            raw.append((start, pre, k, uid, RUNNING))
            if end is not None:
                raw.append((float(end), post, k, uid, IDLE))
        elif end is not None and float(end) == start and st in (SUCCESS, FAILURE):
            raw.append((start, post, k, uid, st))
        else:
            raw.append((start, pre, k, uid, RUNNING))
            if end is not None and st in (SUCCESS, FAILURE):
                raw.append((float(end), post, k, uid, st))
    raw.sort(key=lambda r: (r[0], r[1], r[2]))
    _executions_in_order(raw)
    b = TransitionBuilder(tree)
    out = [b.add(t, uid, st) for t, _, _, uid, st in raw if uid in tree.nodes]
    notes = []
    if s.get("trace_omitted"):
        notes.append(f"{s['trace_omitted']} trace events from the middle of this run are not in the report "
                     "(a report keeps the first and the last ones)")
    path = [list(map(float, p[:3])) for p in (s.get("path") or [])
            if isinstance(p, (list, tuple)) and len(p) >= 3 and all(isinstance(v, (int, float)) for v in p[:3])]
    return Timeline(tree, out, "report", None, notes, path)


_END = 1 << 30


def _path_key(path: str) -> tuple:
    """"MainTree/Sequence[0]/MoveTo[1]" -> ("MainTree", 0, 1): depth-first order of a trace's paths."""
    parts = path.split("/")
    key: list = [parts[0]]
    for p in parts[1:]:
        m = re.search(r"\[(\d+)\]$", p)
        key.append(int(m.group(1)) if m else 0)
    return tuple(key)


def _executions_in_order(raw: list) -> None:
    """Within one instant, a node's transitions keep the order of its executions (a loop that
    restarts a child in the tick it finished: the end comes before the new start)."""
    i = 0
    while i < len(raw):
        j = i
        while j < len(raw) and raw[j][0] == raw[i][0]:
            j += 1
        slots: dict[int, list[int]] = {}
        for n in range(i, j):
            slots.setdefault(raw[n][3], []).append(n)
        for pos in slots.values():
            if len(pos) > 1:
                items = sorted((raw[n] for n in pos), key=lambda r: (r[2], r[1]))
                for n, item in zip(pos, items):
                    raw[n] = item
        i = j


def read_report(path: str | Path, seed: int | None = None) -> Timeline:
    try:
        report = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as e:
        raise ReportError(f"cannot read {path}: {getattr(e, 'strerror', None) or e}") from None
    except json.JSONDecodeError as e:
        raise ReportError(f"{path} is not JSON ({e.msg} at line {e.lineno})") from None
    if not isinstance(report, dict):
        raise ReportError(f"{path} is not a Treewright simulation report (a JSON object with \"seeds\")")
    return from_report(report, seed)
