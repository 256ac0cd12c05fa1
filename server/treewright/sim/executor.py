"""A tick-exact BehaviorTree.CPP 4 executor.

Runs a ``treewright.bt.document.Document`` with BT.CPP 4.x semantics, read from
the BT.CPP 4.10 sources and cross-checked tick by tick against behaviortreepy 0.1.4
(the real BT.CPP 4.8.2 library) in test/sim/test_btcpp_crosscheck.py. Where 4.8
and 4.10 differ the executor follows 4.10: script operator precedence (``10-4-3``
is 3; ``&&`` binds tighter than ``||``), EntryUpdatedDecorator (SkipUnlessUpdated,
WaitValueUpdate) halting its child, TryCatch (new in 4.10). Time is a simulated
``Clock``: Timeout, Delay and Sleep never look at wall time.

Interface (stable; the PyBullet worlds build on it)::

    class Status(str, Enum): IDLE, RUNNING, SUCCESS, FAILURE, SKIPPED  # values = names
    @dataclass class NodeInfo: uid, type, name, path, line, attrs, tree_id
    class Leaf:                       # base class of user leaves, one instance per XML node
        sync = False                  # True: a SyncActionNode (on_start on every tick, never RUNNING)
        def __init__(self, info, ctx)
        def on_start(self) -> Status  # first tick; RUNNING for async work (a bool also works)
        def on_running(self) -> Status
        def on_halted(self) -> None
    class LeafContext: get_input(port), set_output(port, value), now, blackboard, info
    class Clock: now; advance(dt); call_at(t, fn) -> handle; cancel(handle)   # timers fire in advance()
    class Executor(document, leaves, clock=None, tree_id=None, blackboard=None, record=True,
                   max_wakeups=100, enums=None, max_nodes=MAX_TREE_NODES, deadline=None,
                   max_records=None);  Executor.from_text(text, leaves, palette=None, **kw)
        tick_once() -> Status; halt(); run(step=None, dt=0.1, max_time=600.0, cancel=None,
                                          deadline=None) -> RunResult
        trace: list[TraceEvent]; status_changes: list[(time, uid, prev, new)]
        trace_omitted, changes_omitted: how many records max_records left out of the middle
        nodes: list[Node] (uid order); root_blackboard: Blackboard

``leaves`` maps a node name to a factory ``(NodeInfo, LeafContext) -> Leaf`` (a
Leaf subclass is one). A factory may also return a plain callable
``f(ctx) -> Status|bool`` (a synchronous leaf), and a value may be a ``Status``
(a leaf that always returns it). ``scripted_leaf([...])`` and
``function_leaf(f)`` build test leaves.

Errors: ``ExecutorError`` (with the XML line) when the tree cannot be built
(unknown node without factory, unknown port, missing subtree, recursion, bad
script, a ReactiveSequence with more than one AsyncSequence child) or when a node
fails at tick time the way BT.CPP throws (a required port missing, a script
error, wrong child count); ``PortError`` (a subclass) from ``LeafContext``.
``run`` raises ``treewright.cancel.Cancelled`` when ``cancel`` is set (the tree
is halted first).

Bounded: a tree that would instantiate more than ``max_nodes`` nodes (SubTree copies
included, counted before anything is built: see treewright.check.size, BT304) is an
ExecutorError; ``deadline`` (a ``time.perf_counter()`` value) bounds the wall time of
construction and of ``run`` (``WallTimeExceeded``, checked every few hundred nodes built
and before every tick); ``max_records`` keeps the trace and the status changes to their
first and last records (the middle is dropped as the run goes, and counted).

Semantics worth knowing:
- a tick is BT.CPP's ``tickExactlyOnce``; ``run`` re-ticks at once (without
  advancing the clock) while a node asked for a wake-up, as ``tickWhileRunning``
  does (AsyncSequence, SequenceWithMemory, Repeat, RetryUntilSuccessful yield
  after a child that finished in the same tick), at most ``max_wakeups`` times a step;
- preconditions ``_failureIf _successIf _skipIf _while`` are checked in that
  order, the first three only when the node is IDLE (or SKIPPED), ``_while``
  also while RUNNING (false: halt, SKIPPED); postconditions ``_onSuccess`` /
  ``_onFailure`` then ``_post`` run when the node completes, ``_onHalted`` when
  it is halted; a SKIPPED node stays IDLE;
- Timeout halts its running child from a clock timer at the deadline (between two ticks,
  as BT.CPP's timer thread does); the next tick returns FAILURE. Delay and Sleep complete
  on the first tick at or after their deadline; Delay's first tick is always RUNNING;
- ``halt()`` is ``Tree::haltTree``: halts the root, then every node (so every
  ``_onHalted`` script runs), then resets the root;
- trace: one TraceEvent per execution of a node: ``start`` when it left IDLE,
  ``end`` when it completed (SUCCESS/FAILURE), was skipped (SKIPPED, start=end)
  or was halted (status IDLE, halted=True); events still open have end=None.
"""
from __future__ import annotations

import gc
import heapq
import math
import re
import threading
import time
from collections import deque
from dataclasses import dataclass
from typing import Any, Callable

from ..bt import types as BTT
from ..bt.document import Document, element_children, node_type
from ..bt.palette import RESERVED_ATTRS, NodeModel
from ..cancel import Cancelled
from ..check.size import MAX_TREE_NODES, Sizes
from ..bt.script import Script, ScriptError, ScriptSyntaxError, assign_value, parse_script, to_bool
from ..bt.status import Status
from ..bt.values import STRING_TYPES, convert_from_string, convert_value, format_value, norm_type

__all__ = [
    "Status",
    "NodeInfo",
    "Leaf",
    "LeafContext",
    "Clock",
    "Executor",
    "ExecutorError",
    "PortError",
    "WallTimeExceeded",
    "MAX_TREE_NODES",
    "TraceEvent",
    "RunResult",
    "Blackboard",
    "ScriptedLeaf",
    "FunctionLeaf",
    "scripted_leaf",
    "function_leaf",
    "convert_from_string",
    "convert_value",
]


IDLE, RUNNING, SUCCESS, FAILURE, SKIPPED = (
    Status.IDLE, Status.RUNNING, Status.SUCCESS, Status.FAILURE, Status.SKIPPED
)
_TIME_EPS = 1e-9
_INT_RE = re.compile(r"[+-]?\d+$")
_BY_VALUE = {s.value: s for s in Status}


class ExecutorError(Exception):
    """The tree cannot be built or failed the way BT.CPP throws; the message has the line."""

    def __init__(self, message: str, line: int | None = None, path: str | None = None):
        super().__init__(message)
        self.line = line
        self.path = path


class PortError(ExecutorError):
    """A port is missing or its value cannot be converted to the port's type."""


class WallTimeExceeded(Exception):
    """The executor's wall-clock deadline passed (while building the tree or between two ticks)."""

    def __init__(self, message: str, phase: str):
        super().__init__(message)
        self.phase = phase  # "build" or "run"


# ---------------------------------------------------------------------------
# values (conversion to a port type: treewright.bt.values)

def _is_pointer(raw: str) -> bool:
    return len(raw) >= 3 and raw[0] == "{" and raw[-1] == "}"


def _strip_pointer(raw: str) -> str:
    return raw[1:-1].strip()


# ---------------------------------------------------------------------------
# blackboard

class Entry:
    __slots__ = ("value", "type", "seq", "stamp", "_bb")

    def __init__(self, value=None, type_name: str | None = None, bb=None):
        self.value = value
        self.type = norm_type(type_name)
        self.seq = 0
        self.stamp = 0.0
        self._bb = bb

    def touch(self):
        self.seq += 1
        if self._bb is not None:
            self.stamp = self._bb._now()

    def __repr__(self):
        return f"Entry({self.value!r}, type={self.type!r}, seq={self.seq})"


class Blackboard:
    """BT.CPP's Blackboard: entries with a type and an update counter; SubTree
    blackboards remap keys to their parent, or share all (``_autoremap``);
    ``@key`` always means the root blackboard; keys starting with ``_`` are private."""

    def __init__(self, parent: "Blackboard | None" = None, values: dict | None = None, clock=None,
                 enums: dict[str, int] | None = None):
        self.parent = parent
        self._enums = dict(enums) if enums else None
        self.entries: dict[str, Entry] = {}
        self.remap: dict[str, str] = {}
        self.autoremap = False
        self.clock = clock if clock is not None else (parent.clock if parent else None)
        for k, v in (values or {}).items():
            self.set(k, v)

    def _now(self) -> float:
        return self.clock.now if self.clock is not None else 0.0

    @property
    def enums(self) -> dict[str, int] | None:
        """Scripting enums (BT.CPP's registerScriptingEnum), shared by the whole tree."""
        return self.root._enums

    @enums.setter
    def enums(self, value):
        self.root._enums = dict(value) if value else None

    @property
    def root(self) -> "Blackboard":
        b = self
        while b.parent is not None:
            b = b.parent
        return b

    def get_entry(self, key: str) -> Entry | None:
        if key.startswith("@"):
            return self.root.get_entry(key[1:])
        e = self.entries.get(key)
        if e is not None:
            return e
        if self.parent is not None:
            ext = self.remap.get(key)
            if ext is not None:
                return self.parent.get_entry(ext)
            if self.autoremap and not key.startswith("_"):
                return self.parent.get_entry(key)
        return None

    def create_entry(self, key: str, type_name: str | None = None) -> Entry:
        if key.startswith("@"):
            return self.root.create_entry(key[1:], type_name)
        e = self.entries.get(key)
        if e is not None:
            return e
        if self.parent is not None:
            ext = self.remap.get(key)
            if ext is not None:
                return self.parent.create_entry(ext, type_name)
            if self.autoremap and not key.startswith("_"):
                return self.parent.create_entry(key, type_name)
        e = Entry(None, type_name, self)
        self.entries[key] = e
        return e

    # convenient dict-like API for leaves and tests
    def get(self, key: str, default=None):
        e = self.get_entry(key)
        return default if e is None or e.value is None else e.value

    def __getitem__(self, key: str):
        e = self.get_entry(key)
        if e is None or e.value is None:
            raise KeyError(key)
        return e.value

    def __contains__(self, key: str) -> bool:
        e = self.get_entry(key)
        return e is not None and e.value is not None

    def set(self, key: str, value) -> None:
        e = self.get_entry(key) or self.create_entry(key)
        if e.type is not None:
            try:
                value = convert_value(value, e.type)
            except ValueError as err:
                raise PortError(f"blackboard entry [{key}] has type [{e.type}]: {err}") from None
        e.value = value
        e.touch()

    __setitem__ = set

    def unset(self, key: str) -> None:
        if key.startswith("@"):
            self.root.unset(key[1:])
            return
        if key in self.entries:
            del self.entries[key]
            return
        if self.parent is not None:
            ext = self.remap.get(key)
            if ext is not None:
                self.parent.unset(ext)
            elif self.autoremap and not key.startswith("_"):
                self.parent.unset(key)

    def keys(self) -> list[str]:
        return [k for k, e in self.entries.items() if e.value is not None]

    def to_dict(self) -> dict:
        return {k: e.value for k, e in self.entries.items() if e.value is not None}

    def __repr__(self):
        return f"Blackboard({self.to_dict()!r})"


# ---------------------------------------------------------------------------
# public data types

@dataclass
class NodeInfo:
    uid: int
    type: str
    name: str
    path: str
    line: int
    attrs: dict[str, str]
    tree_id: str
    category: str = "Action"


@dataclass(slots=True)
class TraceEvent:
    uid: int
    path: str
    type: str
    name: str
    line: int
    start: float
    end: float | None
    status: Status
    halted: bool = False
    tree_id: str = ""

    def to_dict(self) -> dict:
        return {
            "uid": self.uid, "path": self.path, "type": self.type, "name": self.name,
            "line": self.line, "start": self.start, "end": self.end,
            "status": self.status.value, "halted": self.halted, "tree_id": self.tree_id,
        }


@dataclass
class RunResult:
    status: Status  # the last root status (RUNNING when timed out)
    time: float
    ticks: int
    timed_out: bool


class Clock:
    """Simulated time in seconds, with timers (BT.CPP's TimerQueue on simulated time).

    ``call_at(t, fn)`` runs ``fn()`` when ``advance`` passes ``t`` (with ``now`` set to
    ``t`` while it runs), in time order; ``cancel(handle)`` drops a timer."""

    def __init__(self, now: float = 0.0):
        self.now = float(now)
        self._timers: list[tuple[float, int, Callable[[], None]]] = []
        self._cancelled: set[int] = set()
        self._next = 0

    def call_at(self, t: float, fn: Callable[[], None]) -> int:
        self._next += 1
        heapq.heappush(self._timers, (float(t), self._next, fn))
        return self._next

    def cancel(self, handle: int | None) -> None:
        if handle is not None:
            self._cancelled.add(handle)

    def advance(self, dt: float) -> None:
        if dt < 0:
            raise ValueError("time cannot go backwards")
        target = self.now + dt
        timers = self._timers
        while timers and timers[0][0] <= target + _TIME_EPS:
            t, handle, fn = heapq.heappop(timers)
            if handle in self._cancelled:
                self._cancelled.discard(handle)
                continue
            self.now = max(self.now, min(t, target))
            fn()
        self.now = target

    def __repr__(self):
        return f"Clock({self.now})"


class LeafContext:
    """What a leaf sees: its ports, the blackboard and the simulated time."""

    __slots__ = ("_node", "info", "blackboard")

    def __init__(self, node: "Node"):
        self._node = node
        self.info = node.info
        self.blackboard = node.bb

    @property
    def now(self) -> float:
        return self._node.ex.clock.now

    def get_input(self, port: str, default=...):
        """The port's value converted to its palette type. Raises PortError when
        missing (and no ``default`` given) or not convertible."""
        v = self._node.get_input(port, required=default is ...)
        return default if v is _MISSING else v

    def has_input(self, port: str) -> bool:
        return self._node.get_input(port, required=False) is not _MISSING

    def set_output(self, port: str, value) -> None:
        self._node.set_output(port, value)

    def __repr__(self):
        return f"LeafContext({self.info.path})"


class Leaf:
    """Base class of user leaves (world skills). One instance per XML node."""

    sync = False

    def __init__(self, info: NodeInfo, ctx: LeafContext):
        self.info = info
        self.ctx = ctx

    def on_start(self) -> Status:
        return SUCCESS

    def on_running(self) -> Status:
        return SUCCESS

    def on_halted(self) -> None:
        return None


class FunctionLeaf(Leaf):
    """A synchronous leaf from ``fn(ctx) -> Status | bool`` (called on every tick)."""

    sync = True

    def __init__(self, info, ctx, fn):
        super().__init__(info, ctx)
        self.fn = fn

    def on_start(self):
        return self.fn(self.ctx)


class ScriptedLeaf(Leaf):
    """A test leaf: each tick (first or later) returns the next status of ``statuses``
    (cycling when ``cycle``, else repeating the last). ``log`` gets ("tick"|"halt", uid)."""

    def __init__(self, info, ctx, statuses, cycle=True, log=None):
        super().__init__(info, ctx)
        self.statuses = [_as_status(s) for s in statuses] or [SUCCESS]
        self.cycle = cycle
        self.i = 0
        self.log = log

    def _next(self):
        if self.log is not None:
            self.log.append(("tick", self.info.uid))
        n = len(self.statuses)
        s = self.statuses[self.i % n if self.cycle else min(self.i, n - 1)]
        self.i += 1
        return s

    on_start = _next
    on_running = _next

    def on_halted(self):
        if self.log is not None:
            self.log.append(("halt", self.info.uid))


def scripted_leaf(statuses, cycle=True, log=None):
    """A factory of ScriptedLeaf (one status list shared by every instance; each
    instance keeps its own position)."""
    return lambda info, ctx: ScriptedLeaf(info, ctx, statuses, cycle, log)


def function_leaf(fn):
    return lambda info, ctx: FunctionLeaf(info, ctx, fn)


def _as_status(v) -> Status:
    if isinstance(v, Status):
        return v
    if v is True:
        return SUCCESS
    if v is False:
        return FAILURE
    if isinstance(v, str):
        try:
            return Status(v.upper())
        except ValueError:
            pass
    raise ExecutorError(f"a leaf returned {v!r}, not a Status")


_MISSING = object()
_PRE = ("_failureIf", "_successIf", "_skipIf", "_while")
_POST = ("_onSuccess", "_onFailure", "_post", "_onHalted")
_NOT_PORTS = RESERVED_ATTRS


# ---------------------------------------------------------------------------
# nodes

class Node:
    """One node of the instantiated tree (internal; leaves use LeafContext)."""

    __slots__ = ("ex", "uid", "info", "status", "children", "bb", "model", "raw", "pre", "post",
                 "__dict__")

    kind = "Action"

    def __init__(self, ex: "Executor", info: NodeInfo, bb: Blackboard, model: NodeModel | None,
                 raw: dict[str, str]):
        self.ex = ex
        self.uid = info.uid
        self.info = info
        self.status = IDLE
        self.children: list[Node] = []
        self.bb = bb
        self.model = model
        self.raw = raw  # port name -> raw string (XML attribute or model default)
        self.pre = None  # tuple of 4 Script|None
        self.post = None  # tuple of 4 Script|None

    # -- BT.CPP TreeNode::executeTick -------------------------------------
    def execute_tick(self) -> Status:
        if self.pre is not None:
            new = self._check_pre()
            if new is None:
                new = self._tick()
        else:
            new = self._tick()
        if new is SUCCESS or new is FAILURE:
            if self.post is not None:
                self._check_post(new)
        if new is SKIPPED:
            ex = self.ex
            if ex.record:
                ex._log.append((ex.clock.now, self.uid, None, "SKIPPED"))
        else:
            self.set_status(new)
        return new

    def _tick(self) -> Status:
        try:
            return self.tick()
        except (ExecutorError, Cancelled):
            raise
        except ScriptError as e:
            raise self.error(str(e)) from None
        except Exception as e:  # a bug in a leaf: say which node (BT.CPP's NodeExecutionError)
            raise self.error(f"{type(e).__name__}: {e}") from e

    def tick(self) -> Status:  # pragma: no cover - abstract
        raise NotImplementedError

    def _check_pre(self):
        st = self.status
        env = self.bb
        for idx, script in enumerate(self.pre):
            if script is None:
                continue
            if st is IDLE or st is SKIPPED:
                v = self._eval(script, _PRE[idx])
                if v:
                    if idx == 0:
                        return FAILURE
                    if idx == 1:
                        return SUCCESS
                    if idx == 2:
                        return SKIPPED
                elif idx == 3:
                    return SKIPPED
            elif st is RUNNING and idx == 3:
                if not self._eval(script, "_while"):
                    self.halt_node()
                    return SKIPPED
        return None

    def _eval(self, script: Script, attr: str) -> bool:
        try:
            return to_bool(script.evaluate(self.bb))
        except ScriptError as e:
            raise self.error(f"{attr}: {e}") from None

    def _run_script(self, script: Script, attr: str):
        try:
            script.evaluate(self.bb)
        except ScriptError as e:
            raise self.error(f"{attr}: {e}") from None

    def _check_post(self, st: Status):
        on_success, on_failure, always, _ = self.post
        if st is SUCCESS and on_success is not None:
            self._run_script(on_success, "_onSuccess")
        elif st is FAILURE and on_failure is not None:
            self._run_script(on_failure, "_onFailure")
        if always is not None:
            self._run_script(always, "_post")

    # -- status bookkeeping (BT.CPP setStatus / resetStatus) ---------------
    def set_status(self, new: Status) -> None:
        prev = self.status
        if prev is new:
            return
        self.status = new
        ex = self.ex
        if ex.record:
            # plain strings keep the log out of the garbage collector's way
            ex._log.append((ex.clock.now, self.uid, prev._value_, new._value_))

    def reset_status(self) -> None:
        prev = self.status
        if prev is IDLE:
            return
        self.status = IDLE
        ex = self.ex
        if ex.record:
            ex._log.append((ex.clock.now, self.uid, prev._value_, "IDLE"))

    def halt_node(self) -> None:
        self.halt()
        if self.post is not None and self.post[3] is not None:
            self._run_script(self.post[3], "_onHalted")

    def halt(self) -> None:
        self.reset_status()

    def halt_child(self, i: int) -> None:
        c = self.children[i]
        if c.status is RUNNING:
            c.halt_node()
        c.reset_status()

    def reset_children(self) -> None:
        for c in self.children:
            if c.status is RUNNING:
                c.halt_node()
            c.reset_status()

    def wake_up(self) -> None:
        self.ex._wake = True

    # -- ports ---------------------------------------------------------------
    def port_type(self, port: str) -> str | None:
        m = self.model
        if m is not None:
            p = m.ports.get(port)
            if p is not None:
                return p.type
        return None

    def get_input(self, port: str, required: bool = True, type_name: str | None = ...):
        raw = self.raw.get(port)
        if raw is None:
            if required:
                raise PortError(f"Missing input port [{port}]", self.info.line, self.info.path)
            return _MISSING
        t = self.port_type(port) if type_name is ... else type_name
        if raw == "{=}" or raw == "=":
            raw = "{" + port + "}"
        if _is_pointer(raw):
            key = _strip_pointer(raw)
            e = self.bb.get_entry(key)
            if e is None or e.value is None:
                if required:
                    raise PortError(
                        f"{self.info.type} (line {self.info.line}): input port [{port}] points to the "
                        f"blackboard entry [{key}], which is not set",
                        self.info.line, self.info.path,
                    )
                return _MISSING
            v = e.value
        else:
            v = raw
        try:
            return convert_value(v, t)
        except ValueError as err:
            raise PortError(
                f"{self.info.type} (line {self.info.line}): port [{port}]: {err}",
                self.info.line, self.info.path,
            ) from None

    def output_key(self, port: str) -> str | None:
        raw = self.raw.get(port)
        if raw is None:
            return None
        if raw == "{=}" or raw == "=":
            return port
        if _is_pointer(raw):
            return _strip_pointer(raw)
        return None

    def set_output(self, port: str, value) -> None:
        key = self.output_key(port)
        if key is None:
            raw = self.raw.get(port)
            if raw is None:
                raise PortError(f"{self.info.type} (line {self.info.line}): output port [{port}] is not "
                                f"connected to the blackboard", self.info.line, self.info.path)
            raise PortError(f"{self.info.type} (line {self.info.line}): output port [{port}] must be a "
                            f"blackboard pointer like {{key}}, not '{raw}'", self.info.line, self.info.path)
        t = self.port_type(port)
        try:
            value = convert_value(value, t)
        except ValueError as err:
            raise PortError(f"{self.info.type} (line {self.info.line}): port [{port}]: {err}",
                            self.info.line, self.info.path) from None
        e = self.bb.get_entry(key) or self.bb.create_entry(key, t)
        if e.type is not None and e.type != norm_type(t):
            try:
                value = convert_value(value, e.type)
            except ValueError as err:
                raise PortError(f"{self.info.type} (line {self.info.line}): port [{port}]: {err}",
                                self.info.line, self.info.path) from None
        e.value = value
        e.touch()

    def required(self, port: str, node_name: str):
        v = self.get_input(port, required=False)
        if v is _MISSING:
            raise self.error(f"Missing parameter [{port}] in {node_name}")
        return v

    def error(self, msg: str) -> ExecutorError:
        return ExecutorError(f"{self.info.type} '{self.info.name}' (line {self.info.line}, "
                             f"{self.info.path}): {msg}", self.info.line, self.info.path)

    def __repr__(self):
        return f"<{self.info.path} {self.status.value}>"


# -- controls -----------------------------------------------------------------

class ControlNode(Node):
    kind = "Control"

    def halt(self):
        self.reset_children()
        self.reset_status()


class SequenceNode(ControlNode):
    asynch = False

    def __init__(self, *a):
        super().__init__(*a)
        self.idx = 0
        self.skipped = 0

    def halt(self):
        self.idx = 0
        self.skipped = 0
        ControlNode.halt(self)

    def tick(self):
        children = self.children
        n = len(children)
        if self.status is not RUNNING:
            self.skipped = 0
        self.set_status(RUNNING)
        while self.idx < n:
            child = children[self.idx]
            prev = child.status
            st = child.execute_tick()
            if st is RUNNING:
                return RUNNING
            if st is FAILURE:
                self.reset_children()
                self.idx = 0
                return FAILURE
            if st is SUCCESS:
                self.idx += 1
                if self.asynch and prev is IDLE and self.idx < n:
                    self.wake_up()
                    return RUNNING
            elif st is SKIPPED:
                self.idx += 1
                self.skipped += 1
            else:
                raise self.error("A child should not return IDLE")
        all_skipped = self.skipped == n
        if self.idx == n:
            self.reset_children()
            self.idx = 0
            self.skipped = 0
        return SKIPPED if all_skipped else SUCCESS


class AsyncSequenceNode(SequenceNode):
    asynch = True


class SequenceWithMemoryNode(ControlNode):
    def __init__(self, *a):
        super().__init__(*a)
        self.idx = 0
        self.skipped = 0

    def halt(self):
        # BT.CPP keeps current_child_idx_ on halt
        ControlNode.halt(self)

    def tick(self):
        children = self.children
        n = len(children)
        if self.status is not RUNNING:
            self.skipped = 0
        self.set_status(RUNNING)
        while self.idx < n:
            child = children[self.idx]
            prev = child.status
            st = child.execute_tick()
            if st is RUNNING:
                return RUNNING
            if st is FAILURE:
                for i in range(self.idx, n):
                    self.halt_child(i)
                return FAILURE
            if st is SUCCESS:
                self.idx += 1
                if prev is IDLE and self.idx < n:
                    self.wake_up()
                    return RUNNING
            elif st is SKIPPED:
                self.idx += 1
                self.skipped += 1
            else:
                raise self.error("A child should not return IDLE")
        all_skipped = self.skipped == n
        if self.idx == n:
            self.reset_children()
            self.idx = 0
            self.skipped = 0
        return SKIPPED if all_skipped else SUCCESS


class FallbackNode(ControlNode):
    asynch = False

    def __init__(self, *a):
        super().__init__(*a)
        self.idx = 0
        self.skipped = 0

    def halt(self):
        self.idx = 0
        self.skipped = 0
        ControlNode.halt(self)

    def tick(self):
        children = self.children
        n = len(children)
        if self.status is not RUNNING:
            self.skipped = 0
        self.set_status(RUNNING)
        while self.idx < n:
            child = children[self.idx]
            prev = child.status
            st = child.execute_tick()
            if st is RUNNING:
                return RUNNING
            if st is SUCCESS:
                self.reset_children()
                self.idx = 0
                return SUCCESS
            if st is FAILURE:
                self.idx += 1
                if self.asynch and prev is IDLE and self.idx < n:
                    self.wake_up()
                    return RUNNING
            elif st is SKIPPED:
                self.idx += 1
                self.skipped += 1
            else:
                raise self.error("A child should not return IDLE")
        all_skipped = self.skipped == n
        if self.idx == n:
            self.reset_children()
            self.idx = 0
            self.skipped = 0
        return SKIPPED if all_skipped else FAILURE


class AsyncFallbackNode(FallbackNode):
    asynch = True


class ReactiveSequenceNode(ControlNode):
    def __init__(self, *a):
        super().__init__(*a)
        self.running_child = -1

    def halt(self):
        self.running_child = -1
        ControlNode.halt(self)

    def tick(self):
        all_skipped = True
        if self.status is IDLE:
            self.running_child = -1
        self.set_status(RUNNING)
        children = self.children
        for index, child in enumerate(children):
            st = child.execute_tick()
            all_skipped = all_skipped and st is SKIPPED
            if st is RUNNING:
                for i in range(len(children)):
                    if i != index:
                        self.halt_child(i)
                if self.running_child == -1:
                    self.running_child = index
                return RUNNING
            if st is FAILURE:
                self.reset_children()
                return FAILURE
            if st is SKIPPED:
                self.halt_child(index)
            elif st is not SUCCESS:
                raise self.error("A child should not return IDLE")
        self.reset_children()
        return SKIPPED if all_skipped else SUCCESS


class ReactiveFallbackNode(ReactiveSequenceNode):
    def tick(self):
        all_skipped = True
        if self.status is IDLE:
            self.running_child = -1
        self.set_status(RUNNING)
        children = self.children
        for index, child in enumerate(children):
            st = child.execute_tick()
            all_skipped = all_skipped and st is SKIPPED
            if st is RUNNING:
                for i in range(len(children)):
                    if i != index:
                        self.halt_child(i)
                if self.running_child == -1:
                    self.running_child = index
                return RUNNING
            if st is SUCCESS:
                self.reset_children()
                return SUCCESS
            if st is SKIPPED:
                self.halt_child(index)
            elif st is not FAILURE:
                raise self.error("A child should not return IDLE")
        self.reset_children()
        return SKIPPED if all_skipped else FAILURE


class IfThenElseNode(ControlNode):
    def __init__(self, *a):
        super().__init__(*a)
        self.child_idx = 0

    def halt(self):
        self.child_idx = 0
        ControlNode.halt(self)

    def tick(self):
        n = len(self.children)
        if n not in (2, 3):
            raise self.error("IfThenElseNode must have either 2 or 3 children")
        self.set_status(RUNNING)
        if self.child_idx == 0:
            cond = self.children[0].execute_tick()
            if cond is RUNNING:
                return RUNNING
            if cond is SUCCESS:
                self.child_idx = 1
            elif cond is FAILURE:
                if n == 3:
                    self.child_idx = 2
                else:
                    return FAILURE
        if self.child_idx > 0:
            st = self.children[self.child_idx].execute_tick()
            if st is RUNNING:
                return RUNNING
            self.reset_children()
            self.child_idx = 0
            return st
        raise self.error("Something unexpected happened in IfThenElseNode (the condition was SKIPPED)")


class WhileDoElseNode(ControlNode):
    def tick(self):
        n = len(self.children)
        if n not in (2, 3):
            raise self.error("WhileDoElseNode must have either 2 or 3 children")
        self.set_status(RUNNING)
        cond = self.children[0].execute_tick()
        if cond is RUNNING:
            return RUNNING
        st = IDLE
        if cond is SUCCESS:
            if n == 3:
                self.halt_child(2)
            st = self.children[1].execute_tick()
        elif cond is FAILURE:
            if n == 3:
                self.halt_child(1)
                st = self.children[2].execute_tick()
            else:
                st = FAILURE
        if st is RUNNING:
            return RUNNING
        self.reset_children()
        if st is IDLE:
            raise self.error("the condition of WhileDoElse was SKIPPED")
        return st


class ParallelNode(ControlNode):
    def __init__(self, *a):
        super().__init__(*a)
        self.completed: set[int] = set()
        self.success_count = 0
        self.failure_count = 0
        self.s_thr = -1
        self.f_thr = 1

    def _threshold(self, t: int) -> int:
        n = len(self.children)
        return max(n + t + 1, 0) if t < 0 else t

    def clear(self):
        self.completed.clear()
        self.success_count = 0
        self.failure_count = 0

    def halt(self):
        self.clear()
        ControlNode.halt(self)

    def tick(self):
        self.s_thr = self.required("success_count", "ParallelNode")
        self.f_thr = self.required("failure_count", "ParallelNode")
        n = len(self.children)
        req_s = self._threshold(self.s_thr)
        req_f = self._threshold(self.f_thr)
        if n < req_s:
            raise self.error("Number of children is less than threshold. Can never succeed.")
        if n < req_f:
            raise self.error("Number of children is less than threshold. Can never fail.")
        self.set_status(RUNNING)
        skipped = 0
        for i, child in enumerate(self.children):
            if i not in self.completed:
                st = child.execute_tick()
                if st is SKIPPED:
                    skipped += 1
                elif st is SUCCESS:
                    self.completed.add(i)
                    self.success_count += 1
                elif st is FAILURE:
                    self.completed.add(i)
                    self.failure_count += 1
                elif st is not RUNNING:
                    raise self.error("A child should not return IDLE")
            if self.success_count >= req_s or (self.s_thr < 0 and self.success_count + skipped >= req_s):
                self.clear()
                self.reset_children()
                return SUCCESS
            if (n - self.failure_count) < req_s or self.failure_count == req_f:
                self.clear()
                self.reset_children()
                return FAILURE
        return SKIPPED if skipped == n else RUNNING


class ParallelAllNode(ControlNode):
    def __init__(self, *a):
        super().__init__(*a)
        self.completed: set[int] = set()
        self.failure_count = 0

    def halt(self):
        self.completed.clear()
        self.failure_count = 0
        ControlNode.halt(self)

    def tick(self):
        mf = self.required("max_failures", "ParallelAllNode")
        n = len(self.children)
        thr = max(n + mf + 1, 0) if mf < 0 else mf
        if n < thr:
            raise self.error("Number of children is less than threshold. Can never fail.")
        self.set_status(RUNNING)
        skipped = 0
        for i, child in enumerate(self.children):
            if i in self.completed:
                continue
            st = child.execute_tick()
            if st is SUCCESS:
                self.completed.add(i)
            elif st is FAILURE:
                self.completed.add(i)
                self.failure_count += 1
            elif st is SKIPPED:
                skipped += 1
            elif st is not RUNNING:
                raise self.error("A child should not return IDLE")
        if skipped == n:
            return SKIPPED
        if skipped + len(self.completed) >= n:
            for i in range(n):
                self.halt_child(i)
            self.completed.clear()
            st = FAILURE if self.failure_count >= thr else SUCCESS
            self.failure_count = 0
            return st
        return RUNNING


class TryCatchNode(ControlNode):
    def __init__(self, *a):
        super().__init__(*a)
        self.idx = 0
        self.skipped = 0
        self.in_catch = False

    def halt(self):
        coh = self.get_input("catch_on_halt", required=False)
        n = len(self.children)
        if coh is True and not self.in_catch and self.status is RUNNING and n >= 2:
            for i in range(n - 1):
                self.halt_child(i)
            if self.children[-1].execute_tick() is RUNNING:
                self.halt_child(n - 1)
        self.idx = 0
        self.skipped = 0
        self.in_catch = False
        ControlNode.halt(self)

    def tick(self):
        n = len(self.children)
        if n < 2:
            raise self.error("TryCatch requires at least 2 children")
        if self.status is not RUNNING:
            self.skipped = 0
            self.in_catch = False
        self.set_status(RUNNING)
        try_count = n - 1
        if self.in_catch:
            st = self.children[-1].execute_tick()
            if st is RUNNING:
                return RUNNING
            self.reset_children()
            self.idx = 0
            self.in_catch = False
            return FAILURE
        while self.idx < try_count:
            st = self.children[self.idx].execute_tick()
            if st is RUNNING:
                return RUNNING
            if st is FAILURE:
                self.reset_children()
                self.idx = 0
                self.in_catch = True
                return self.tick()
            if st is SUCCESS:
                self.idx += 1
            elif st is SKIPPED:
                self.idx += 1
                self.skipped += 1
            else:
                raise self.error("A child should not return IDLE")
        all_skipped = self.skipped == try_count
        self.reset_children()
        self.idx = 0
        self.skipped = 0
        return SKIPPED if all_skipped else SUCCESS


def _switch_equal(v1: str, v2: str, enums=None) -> bool:
    """BT::details::CheckStringEquality: as strings, then as ints (or enums), then as reals."""
    if v1 == v2:
        return True

    def as_int(s):
        if enums and s in enums:
            return int(enums[s])
        return int(s) if _INT_RE.match(s) else None

    i1, i2 = as_int(v1), as_int(v2)
    if i1 is not None and i2 is not None and i1 == i2:
        return True
    try:
        a = float(enums[v1]) if enums and v1 in enums else float(v1)
        b = float(enums[v2]) if enums and v2 in enums else float(v2)
    except ValueError:
        return False
    if not (math.isfinite(a) and math.isfinite(b)):
        return a == b
    return abs(a - b) <= 1.1920928955078125e-07


class SwitchNode(ControlNode):
    def __init__(self, *a, cases: int = 2):
        super().__init__(*a)
        self.cases = cases
        self.running_child = -1

    def halt(self):
        self.running_child = -1
        ControlNode.halt(self)

    def tick(self):
        if len(self.children) != self.cases + 1:
            raise self.error("Wrong number of children in SwitchNode; must be (num_cases + default)")
        match = self.cases
        var = self.get_input("variable", required=False, type_name="std::string")
        if var is not _MISSING:
            var = format_value(var)
            for i in range(self.cases):
                val = self.get_input(f"case_{i + 1}", required=False, type_name="std::string")
                if val is not _MISSING and _switch_equal(var, format_value(val), self.bb.enums):
                    match = i
                    break
        if self.running_child != -1 and self.running_child != match:
            self.halt_child(self.running_child)
        st = self.children[match].execute_tick()
        if st is SKIPPED:
            self.running_child = -1
            return SKIPPED
        if st is RUNNING:
            self.running_child = match
        else:
            self.reset_children()
            self.running_child = -1
        return st


# -- decorators ----------------------------------------------------------------

class DecoratorNode(Node):
    kind = "Decorator"

    @property
    def child(self) -> Node:
        return self.children[0]

    def execute_tick(self):
        st = Node.execute_tick(self)
        c = self.children[0]
        cs = c.status
        if cs is SUCCESS or cs is FAILURE:
            c.reset_status()
        return st

    def halt(self):
        self.reset_child()
        self.reset_status()

    def reset_child(self):
        c = self.children[0]
        if c.status is RUNNING:
            c.halt_node()
        c.reset_status()


class InverterNode(DecoratorNode):
    def tick(self):
        self.set_status(RUNNING)
        st = self.child.execute_tick()
        if st is SUCCESS:
            self.reset_child()
            return FAILURE
        if st is FAILURE:
            self.reset_child()
            return SUCCESS
        if st is RUNNING or st is SKIPPED:
            return st
        raise self.error("A child should not return IDLE")


class ForceSuccessNode(DecoratorNode):
    forced = SUCCESS

    def tick(self):
        self.set_status(RUNNING)
        st = self.child.execute_tick()
        if st is SUCCESS or st is FAILURE:
            self.reset_child()
            return self.forced
        return st


class ForceFailureNode(ForceSuccessNode):
    forced = FAILURE


class KeepRunningUntilFailureNode(DecoratorNode):
    def tick(self):
        self.set_status(RUNNING)
        st = self.child.execute_tick()
        if st is FAILURE:
            self.reset_child()
            return FAILURE
        if st is SUCCESS:
            self.reset_child()
            return RUNNING
        if st is RUNNING:
            return RUNNING
        return self.status


class RepeatNode(DecoratorNode):
    def __init__(self, *a):
        super().__init__(*a)
        self.count = 0

    def halt(self):
        self.count = 0
        DecoratorNode.halt(self)

    def tick(self):
        num = self.required("num_cycles", "RepeatNode")
        do_loop = self.count < num or num == -1
        self.set_status(RUNNING)
        while do_loop:
            prev = self.child.status
            st = self.child.execute_tick()
            if st is SUCCESS:
                self.count += 1
                do_loop = self.count < num or num == -1
                self.reset_child()
                if prev is IDLE and do_loop:
                    self.wake_up()
                    return RUNNING
            elif st is FAILURE:
                self.count = 0
                self.reset_child()
                return FAILURE
            elif st is RUNNING:
                return RUNNING
            elif st is SKIPPED:
                self.reset_child()
                return SKIPPED
            else:
                raise self.error("A child should not return IDLE")
        self.count = 0
        return SUCCESS


class RetryNode(DecoratorNode):
    def __init__(self, *a):
        super().__init__(*a)
        self.count = 0

    def halt(self):
        self.count = 0
        DecoratorNode.halt(self)

    def tick(self):
        num = self.required("num_attempts", "RetryNode")
        do_loop = self.count < num or num == -1
        self.set_status(RUNNING)
        while do_loop:
            prev = self.child.status
            st = self.child.execute_tick()
            if st is SUCCESS:
                self.count = 0
                self.reset_child()
                return SUCCESS
            if st is FAILURE:
                self.count += 1
                num = self.required("num_attempts", "RetryNode")
                do_loop = self.count < num or num == -1
                self.reset_child()
                if prev is IDLE and do_loop:
                    self.wake_up()
                    return RUNNING
            elif st is RUNNING:
                return RUNNING
            elif st is SKIPPED:
                self.reset_child()
                return SKIPPED
            else:
                raise self.error("A child should not return IDLE")
        self.count = 0
        return FAILURE


class TimeoutNode(DecoratorNode):
    def __init__(self, *a):
        super().__init__(*a)
        self.started = False
        self.deadline = None
        self.child_halted = False
        self.timer = None

    def _cancel_timer(self):
        if self.timer is not None:
            cancel = getattr(self.ex.clock, "cancel", None)
            if cancel is not None:
                cancel(self.timer)
            self.timer = None

    def _fire(self):
        # BT.CPP's timer callback: halt a running child from the timer, between two ticks
        self.timer = None
        if self.started and self.child.status is RUNNING:
            self.child_halted = True
            self.reset_child()
            self.wake_up()

    def halt(self):
        self.started = False
        self.deadline = None
        self._cancel_timer()
        DecoratorNode.halt(self)

    def tick(self):
        msec = self.required("msec", "TimeoutNode")
        clock = self.ex.clock
        now = clock.now
        if not self.started:
            self.started = True
            self.set_status(RUNNING)
            self.child_halted = False
            self.deadline = now + msec / 1000.0 if msec > 0 else None
            if self.deadline is not None and hasattr(clock, "call_at"):
                self.timer = clock.call_at(self.deadline, self._fire)
        elif (self.deadline is not None and now + _TIME_EPS >= self.deadline
              and self.child.status is RUNNING):
            # the timer fired between ticks: BT.CPP halts the child from the timer thread
            self.child_halted = True
            self.reset_child()
        if self.child_halted:
            self.started = False
            self.deadline = None
            self._cancel_timer()
            return FAILURE
        st = self.child.execute_tick()
        if st is SUCCESS or st is FAILURE:
            self.started = False
            self.deadline = None
            self._cancel_timer()
            self.reset_child()
        return st


class DelayNode(DecoratorNode):
    def __init__(self, *a):
        super().__init__(*a)
        self.started = False
        self.due = 0.0

    def halt(self):
        self.started = False
        DecoratorNode.halt(self)

    def tick(self):
        msec = self.required("delay_msec", "DelayNode")
        now = self.ex.clock.now
        if not self.started:
            # BT.CPP starts a timer and returns RUNNING: even delay_msec=0 completes on a later
            # tick (the timer thread fires after this tick; it wakes the tree up)
            self.started = True
            self.set_status(RUNNING)
            self.due = now + msec / 1000.0
            if msec <= 0:
                self.wake_up()
            return RUNNING
        if now + _TIME_EPS >= self.due:
            st = self.child.execute_tick()
            if st is SUCCESS or st is FAILURE:
                self.started = False
                self.reset_child()
            return st
        return RUNNING


class RunOnceNode(DecoratorNode):
    def __init__(self, *a):
        super().__init__(*a)
        self.already = False
        self.returned = IDLE

    def tick(self):
        skip = self.get_input("then_skip", required=False)
        skip = True if skip is _MISSING else bool(skip)
        if self.already:
            return SKIPPED if skip else self.returned
        self.set_status(RUNNING)
        st = self.child.execute_tick()
        if st is SUCCESS or st is FAILURE:
            self.already = True
            self.returned = st
            self.reset_child()
        return st


class PreconditionNode(DecoratorNode):
    def __init__(self, *a):
        super().__init__(*a)
        self.children_running = False
        self._script = None
        self._src = None
        src = self.raw.get("if")
        if src is not None and not _is_pointer(src):
            try:
                self._script = parse_script(src)
            except ScriptSyntaxError as e:
                raise self.error(f"if: {e}") from None
            self._src = src

    def tick(self):
        src = self.required("if", "Precondition")
        if src != self._src:
            try:
                self._script = parse_script(src)
            except ScriptSyntaxError as e:
                raise self.error(f"if: {e}") from None
            self._src = src
        else_st = self.required("else", "Precondition")
        if not isinstance(else_st, Status):
            else_st = convert_from_string(str(else_st), "NodeStatus")
        if not self.children_running:
            self.children_running = self._eval(self._script, "if")
        if not self.children_running:
            return else_st
        st = self.child.execute_tick()
        if st is SUCCESS or st is FAILURE:
            self.reset_child()
            self.children_running = False
        return st


class LoopNode(DecoratorNode):
    elem_type = "std::string"

    def __init__(self, *a):
        super().__init__(*a)
        self.child_running = False
        self.static_queue = None
        self.current = None
        raw = self.raw.get("queue")
        if raw is not None and not _is_pointer(raw) and raw not in ("{=}", "="):
            try:
                self.static_queue = self._parse(raw)
            except ValueError as e:
                raise self.error(f"queue: {e}") from None

    def _parse(self, s: str) -> deque:
        if s == "":
            return deque()
        return deque(convert_from_string(p, self.elem_type) for p in s.split(";"))

    def tick(self):
        popped = False
        if self.status is IDLE:
            self.child_running = False
            self.current = None
            if self.static_queue is not None:
                self.current = deque(self.static_queue)
        if not self.child_running:
            if self.static_queue is None:
                key = self.output_key("queue")
                e = self.bb.get_entry(key) if key else None
                if e is not None and e.value is not None:
                    v = e.value
                    if isinstance(v, deque):
                        self.current = v  # a shared queue: popped in place, as in BT.CPP
                    elif self.current is None:
                        if isinstance(v, (list, tuple)):
                            self.current = deque(v)  # a vector is copied (BT.CPP 4.10)
                        elif isinstance(v, str):
                            try:
                                self.current = self._parse(v)
                            except ValueError as err:
                                raise self.error(f"queue: {err}") from None
                        else:
                            raise self.error("port 'queue' must contain a queue, a list, or a string")
            cur = self.current
            if cur:
                value = cur.popleft()
                popped = True
                if self.raw.get("value") is not None:
                    self.set_output("value", value)
        if not popped and not self.child_running:
            st = self.get_input("if_empty", required=False)
            if st is _MISSING:
                return SUCCESS
            return st if isinstance(st, Status) else convert_from_string(str(st), "NodeStatus")
        if self.status is IDLE:
            self.set_status(RUNNING)
        st = self.child.execute_tick()
        self.child_running = st is RUNNING
        if st is SUCCESS or st is FAILURE:
            self.reset_child()
        if st is FAILURE:
            return FAILURE
        return RUNNING


class LoopIntNode(LoopNode):
    elem_type = "int"


class LoopBoolNode(LoopNode):
    elem_type = "bool"


class LoopDoubleNode(LoopNode):
    elem_type = "double"


class EntryUpdatedDecorator(DecoratorNode):
    if_not_updated = SKIPPED

    def __init__(self, *a):
        super().__init__(*a)
        raw = self.raw.get("entry")
        if not raw:
            raise self.error("Missing port 'entry'")
        self.key = _strip_pointer(raw) if _is_pointer(raw) else raw
        self.seq = 0
        self.still_running = False

    def halt(self):
        self.still_running = False
        DecoratorNode.halt(self)

    def tick(self):
        if self.still_running:
            st = self.child.execute_tick()
            self.still_running = st is RUNNING
            return st
        e = self.bb.get_entry(self.key)
        if e is None:
            return self.if_not_updated
        prev, self.seq = self.seq, e.seq
        if prev == e.seq:
            return self.if_not_updated
        st = self.child.execute_tick()
        self.still_running = st is RUNNING
        return st


class WaitValueUpdateNode(EntryUpdatedDecorator):
    if_not_updated = RUNNING


class SubTreeNode(DecoratorNode):
    kind = "SubTree"

    def tick(self):
        if self.status is IDLE:
            self.set_status(RUNNING)
        st = self.child.execute_tick()
        if st is SUCCESS or st is FAILURE:
            self.reset_child()
        return st


# -- leaves ----------------------------------------------------------------------

class LeafNode(Node):
    """A user leaf (or a built-in one) with BT.CPP's StatefulActionNode / SyncActionNode rules."""

    def __init__(self, *a, impl=None):
        super().__init__(*a)
        self.impl = impl
        self.sync = bool(getattr(impl, "sync", False))

    def tick(self):
        impl = self.impl
        if self.sync:
            st = _as_status(impl.on_start())
            if st is RUNNING:
                raise self.error("a synchronous leaf must never return RUNNING")
            if st is IDLE:
                raise self.error("a leaf must not return IDLE")
            return st
        prev = self.status
        if prev is IDLE:
            st = impl.on_start()
        elif prev is RUNNING:
            st = impl.on_running()
        else:
            return prev
        st = st if st.__class__ is Status else _as_status(st)
        if st is IDLE:
            raise self.error("on_start()/on_running() must not return IDLE")
        return st

    def halt(self):
        if self.status is RUNNING:
            self.impl.on_halted()
        self.reset_status()


class _ConstLeaf(Leaf):
    sync = True

    def __init__(self, info, ctx, status):
        super().__init__(info, ctx)
        self.st = status

    def on_start(self):
        return self.st


class _ScriptLeaf(Leaf):
    sync = True
    condition = False

    def __init__(self, info, ctx):
        super().__init__(info, ctx)
        self._src = None
        self._script = None
        raw = ctx._node.raw.get("code")
        if raw is not None and not _is_pointer(raw):
            self._load(raw)

    def _load(self, src):
        if src != self._src:
            try:
                self._script = parse_script(src)
            except ScriptSyntaxError as e:
                raise self.ctx._node.error(f"code: {e}") from None
            self._src = src

    def on_start(self):
        node = self.ctx._node
        src = node.required("code", "ScriptCondition" if self.condition else "Script")
        self._load(str(src))
        try:
            v = self._script.evaluate(node.bb)
            if self.condition:
                return SUCCESS if to_bool(v) else FAILURE
        except ScriptError as e:
            raise node.error(str(e)) from None
        return SUCCESS


class _ScriptConditionLeaf(_ScriptLeaf):
    condition = True


class _SetBlackboardLeaf(Leaf):
    sync = True

    def on_start(self):
        node = self.ctx._node
        key = node.get_input("output_key", required=False, type_name="std::string")
        if key is _MISSING:  # BT.CPP reads output_key with getInput: "{k}" means the key named by k
            raise node.error("missing port [output_key]")
        key = format_value(key)
        value_raw = node.raw.get("value")
        if value_raw is None:
            raise node.error("missing port [value]")
        bb = node.bb
        dst = bb.get_entry(key)
        if _is_pointer(value_raw):
            src = bb.get_entry(_strip_pointer(value_raw))
            if src is None:
                raise node.error("Can't find the port referred by [value]")
            if dst is None:
                dst = bb.create_entry(key, src.type)
            out = src.value
        else:
            out = value_raw
        if out is None:
            return FAILURE
        if dst is None:
            dst = bb.create_entry(key)
        if dst.type is not None and dst.type not in STRING_TYPES and isinstance(out, str):
            try:
                out = convert_from_string(out, dst.type)
            except ValueError as e:
                raise node.error(f"Can't convert string [{out}] to type [{dst.type}]: {e}") from None
        elif dst.value is not None and dst.type is None and not isinstance(dst.value, str) and isinstance(out, str):
            try:
                out = assign_value(dst, out, key)
            except ScriptError as e:
                raise node.error(str(e)) from None
        dst.value = out
        dst.touch()
        return SUCCESS


class _UnsetBlackboardLeaf(Leaf):
    sync = True

    def on_start(self):
        node = self.ctx._node
        key = node.required("key", "UnsetBlackboard")
        node.bb.unset(str(key))
        return SUCCESS


class _SleepLeaf(Leaf):
    def __init__(self, info, ctx):
        super().__init__(info, ctx)
        self.due = None

    def on_start(self):
        node = self.ctx._node
        msec = node.required("msec", "SleepNode")
        if msec <= 0:
            return SUCCESS
        self.due = self.ctx.now + msec / 1000.0
        return RUNNING

    def on_running(self):
        if self.due is not None and self.ctx.now + _TIME_EPS >= self.due:
            self.due = None
            return SUCCESS
        return RUNNING

    def on_halted(self):
        self.due = None


class _WasEntryUpdatedLeaf(Leaf):
    sync = True

    def __init__(self, info, ctx):
        super().__init__(info, ctx)
        raw = ctx._node.raw.get("entry")
        if not raw:
            raise ctx._node.error("Missing port 'entry'")
        self.key = _strip_pointer(raw) if _is_pointer(raw) else raw
        self.seq = 0

    def on_start(self):
        e = self.ctx._node.bb.get_entry(self.key)
        if e is None:
            return FAILURE
        prev, self.seq = self.seq, e.seq
        return SUCCESS if prev != e.seq else FAILURE


_CONTROLS: dict[str, Callable] = {
    "Sequence": SequenceNode,
    "AsyncSequence": AsyncSequenceNode,
    "SequenceWithMemory": SequenceWithMemoryNode,
    "Fallback": FallbackNode,
    "AsyncFallback": AsyncFallbackNode,
    "ReactiveSequence": ReactiveSequenceNode,
    "ReactiveFallback": ReactiveFallbackNode,
    "IfThenElse": IfThenElseNode,
    "WhileDoElse": WhileDoElseNode,
    "Parallel": ParallelNode,
    "ParallelAll": ParallelAllNode,
    "TryCatch": TryCatchNode,
}
for _n in range(2, 7):
    _CONTROLS[f"Switch{_n}"] = (lambda n: (lambda *a: SwitchNode(*a, cases=n)))(_n)

_DECORATORS: dict[str, Callable] = {
    "Inverter": InverterNode,
    "ForceSuccess": ForceSuccessNode,
    "ForceFailure": ForceFailureNode,
    "KeepRunningUntilFailure": KeepRunningUntilFailureNode,
    "Repeat": RepeatNode,
    "RetryUntilSuccessful": RetryNode,
    "Timeout": TimeoutNode,
    "Delay": DelayNode,
    "RunOnce": RunOnceNode,
    "Precondition": PreconditionNode,
    "LoopInt": LoopIntNode,
    "LoopBool": LoopBoolNode,
    "LoopDouble": LoopDoubleNode,
    "LoopString": LoopNode,
    "SkipUnlessUpdated": EntryUpdatedDecorator,
    "WaitValueUpdate": WaitValueUpdateNode,
}

_BUILTIN_LEAVES: dict[str, Callable] = {
    "AlwaysSuccess": lambda info, ctx: _ConstLeaf(info, ctx, SUCCESS),
    "AlwaysFailure": lambda info, ctx: _ConstLeaf(info, ctx, FAILURE),
    "Script": _ScriptLeaf,
    "ScriptCondition": _ScriptConditionLeaf,
    "SetBlackboard": _SetBlackboardLeaf,
    "UnsetBlackboard": _UnsetBlackboardLeaf,
    "Sleep": _SleepLeaf,
    "WasEntryUpdated": _WasEntryUpdatedLeaf,
}

BUILTIN_NAMES = frozenset(_CONTROLS) | frozenset(_DECORATORS) | frozenset(_BUILTIN_LEAVES) | {"SubTree"}


# ---------------------------------------------------------------------------
# the executor

_TOO_DEEP = ("the tree nests too deep to simulate here (nodes inside SubTrees inside nodes, a few hundred levels "
             "in all: Python's recursion limit): flatten it, or call fewer SubTrees inside each other")


class Executor:
    """Instantiate a tree of a Document and tick it (see the module docstring)."""

    def __init__(self, document: Document, leaves: dict[str, Any] | None = None,
                 clock: Clock | None = None, tree_id: str | None = None,
                 blackboard: dict | Blackboard | None = None, record: bool = True,
                 max_wakeups: int = 100, enums: dict[str, int] | None = None,
                 max_nodes: int | None = MAX_TREE_NODES, deadline: float | None = None,
                 max_records: int | None = None):
        if not isinstance(document, Document):
            raise TypeError("Executor needs a treewright.bt.document.Document")
        if document.root is None:
            p = document.parsed.problem
            raise ExecutorError(f"the XML cannot be parsed: {p.message if p else 'empty document'}")
        self.document = document
        self.leaves = dict(leaves or {})
        self.clock = clock or Clock()
        self.record = record
        self.max_wakeups = max_wakeups
        self.max_nodes = max_nodes
        self.deadline = deadline
        self.max_records = max_records
        self.trace_omitted = 0
        self.changes_omitted = 0
        # one compact log (time, uid, prev, new) of status changes and skips (prev None);
        # trace and status_changes are built from it when read
        self._log: list[tuple] = []
        self._trace: list[TraceEvent] = []
        self._changes: list[tuple[float, int, Status, Status]] = []
        self._open: dict[int, TraceEvent] = {}
        self._seen = 0
        self.nodes: list[Node] = []
        self._wake = False
        self.ticks = 0
        if isinstance(blackboard, Blackboard):
            self.root_blackboard = blackboard
            if blackboard.clock is None:
                blackboard.clock = self.clock
        else:
            self.root_blackboard = Blackboard(clock=self.clock)
            for k, v in (blackboard or {}).items():
                e = self.root_blackboard.create_entry(k, BTT.python_type_name(v))
                e.value = v
                e.touch()
        if enums:
            self.root_blackboard.enums = {**(self.root_blackboard.enums or {}), **enums}
        tid = tree_id if tree_id is not None else document.main_tree_id
        if tid is None:
            if document.tree_elements:
                raise ExecutorError(
                    "the file has several <BehaviorTree> and no main_tree_to_execute: say which tree to run"
                )
            raise ExecutorError("the file has no <BehaviorTree>")
        if tid in document.trees:
            tree_el = document.trees[tid]
        elif tid == "" and len(document.tree_elements) == 1:  # a single tree without ID
            tree_el = document.tree_elements[0]
        elif not document.tree_elements:
            raise ExecutorError("the file has no <BehaviorTree>")
        else:
            raise ExecutorError(f"Can't find a tree with name: {tid}")
        self.tree_id = tid
        if max_nodes is not None:
            sizes = Sizes(document.trees, max_nodes)
            if document.trees.get(tid) is tree_el:
                if sizes.too_big(tid):
                    raise ExecutorError(f"BT304: {sizes.message(tid)}")
            elif sizes.of_element(tree_el) > max_nodes:
                raise ExecutorError(f"BT304: {sizes.message(tid, tree_el)}")
        try:
            self.root = self._build_tree(tree_el, tid, self.root_blackboard, tid or "BehaviorTree", [tid] if tid else [])
        except RecursionError:
            raise ExecutorError(_TOO_DEEP) from None

    @classmethod
    def from_text(cls, text: str, leaves: dict[str, Any] | None = None, palette=None, **kw) -> "Executor":
        """Parse ``text`` (with an optional ``treewright.bt.palette.Palette``) and build the executor."""
        return cls(Document(text, palette), leaves, **kw)

    # -- construction -------------------------------------------------------------
    def _line(self, el) -> int:
        try:
            tp = self.document.parsed.pos(el)
        except Exception:  # pragma: no cover - tolerant scanner never fails on lxml's text
            tp = None
        if tp is not None:
            return self.document.parsed.index.position(tp.start)[0] + 1
        return el.sourceline or 0

    def _build_tree(self, tree_el, tree_id: str, bb: Blackboard, path: str, stack: list[str]) -> Node:
        kids = element_children(tree_el)
        if len(kids) != 1:
            raise ExecutorError(
                f"<BehaviorTree ID=\"{tree_id}\"> (line {self._line(tree_el)}) must have exactly 1 child, "
                f"it has {len(kids)}", self._line(tree_el))
        return self._build(kids[0], tree_id, bb, path, 0, stack)

    def _build(self, el, tree_id: str, bb: Blackboard, parent_path: str, index: int,
               stack: list[str]) -> Node:
        doc = self.document
        line = self._line(el)
        if el.tag == "SubTree":
            ntype = "SubTree"
        else:
            ntype = node_type(el)
        if not ntype:
            raise ExecutorError(f"<{el.tag}> (line {line}) has no ID", line)
        model = doc.palette.get(ntype) if ntype != "SubTree" else doc.palette.get("SubTree")
        attrs = {k: v for k, v in el.attrib.items() if isinstance(k, str)}
        name = attrs.get("name") or (attrs.get("ID") if ntype == "SubTree" else None) or ntype
        path = f"{parent_path}/{ntype}[{index}]"
        uid = len(self.nodes) + 1
        category = model.category if model is not None else ("Action" if ntype in self.leaves else "?")
        info = NodeInfo(uid, ntype, name, path, line, attrs, tree_id, category)
        children_el = element_children(el)

        if ntype == "SubTree":
            return self._build_subtree(el, info, bb, stack, children_el)

        custom = self.leaves.get(ntype)
        builtin = ntype in _CONTROLS or ntype in _DECORATORS or ntype in _BUILTIN_LEAVES
        if model is None and custom is None and not builtin:
            raise ExecutorError(f"Node not recognized: {ntype} (line {line}): it is not a built-in "
                                f"node, not in the palette, and the world has no skill for it", line)
        if not builtin and custom is None:
            raise ExecutorError(f"{model.category} {ntype} (line {line}) has no implementation: the "
                                f"world provides no leaf for it", line)
        strict = model is not None
        if model is None:
            model = NodeModel(ntype, "Action")
        # ports: attributes must be declared by the model (BT.CPP's providedPorts check);
        # a leaf the world provides without a palette model accepts any attribute
        raw: dict[str, str] = {}
        for k, v in attrs.items():
            if k in _NOT_PORTS:
                continue
            if strict and k not in model.ports:
                raise ExecutorError(
                    f"a port with name [{k}] is found in the XML (<{ntype}>, line {line}) but not "
                    f"in the providedPorts() of its registered node type", line)
            raw[k] = v
        for pname, pm in model.ports.items():
            if pname not in raw and pm.default is not None and pm.default != "":
                if pm.direction == "output" and not _is_pointer(pm.default) and pm.default not in ("{=}", "="):
                    continue
                raw[pname] = pm.default
        # blackboard entries for remapped ports get the port's type (BT.CPP creates them at load)
        for pname, rv in raw.items():
            if rv in ("{=}", "="):
                key = pname
            elif _is_pointer(rv):
                key = _strip_pointer(rv)
            else:
                continue
            pm = model.ports.get(pname)
            t = pm.type if pm is not None else None
            if t is not None and norm_type(t) in ("BT::Any", "Any", "AnyTypeAllowed"):
                t = None
            if not key:
                continue
            e = bb.get_entry(key)
            if e is None:
                bb.create_entry(key, t)
            elif BTT.connection_conflict(e.type, t):
                raise ExecutorError(
                    f"{ntype} (line {line}): the port [{pname}] uses the blackboard entry [{key}] as "
                    f"[{t}], but it was created with type [{e.type}]", line)
        pre = post = None
        if any(a in attrs for a in _PRE):
            pre = tuple(self._parse_attr(attrs.get(a), a, ntype, line) for a in _PRE)
        if any(a in attrs for a in _POST):
            post = tuple(self._parse_attr(attrs.get(a), a, ntype, line) for a in _POST)

        if ntype in _CONTROLS and custom is None:
            node = _CONTROLS[ntype](self, info, bb, model, raw)
            self._register(node, pre, post)
            if not children_el:
                raise ExecutorError(f"The node '{ntype}' (line {line}) must have 1 or more children", line)
            if ntype == "ReactiveSequence":
                asyncs = sum(1 for c in children_el if node_type(c) == "AsyncSequence")
                if asyncs > 1:
                    raise ExecutorError(f"A ReactiveSequence cannot have more than one async child "
                                        f"(line {line})", line)
            for i, c in enumerate(children_el):
                node.children.append(self._build(c, tree_id, bb, path, i, stack))
            return node
        if ntype in _DECORATORS and custom is None:
            if len(children_el) != 1:
                raise ExecutorError(f"The node '{ntype}' (line {line}) must have exactly 1 child", line)
            node = _DECORATORS[ntype](self, info, bb, model, raw)
            self._register(node, pre, post)
            node.children.append(self._build(children_el[0], tree_id, bb, path, 0, stack))
            return node
        if model.category in ("Control", "Decorator") and custom is None:  # pragma: no cover
            raise ExecutorError(f"{model.category} {ntype} (line {line}) has no implementation", line)
        if children_el:
            raise ExecutorError(f"The node '{ntype}' (line {line}) is a leaf and cannot have children", line)
        node = LeafNode(self, info, bb, model, raw)
        self._register(node, pre, post)
        factory = custom if custom is not None else _BUILTIN_LEAVES[ntype]
        node.impl = self._make_leaf(factory, node)
        node.sync = bool(getattr(node.impl, "sync", False))
        return node

    def _make_leaf(self, factory, node: LeafNode) -> Leaf:
        if isinstance(factory, Status):
            st = factory
            return _ConstLeaf(node.info, LeafContext(node), st)
        ctx = LeafContext(node)
        try:
            impl = factory(node.info, ctx)
        except ExecutorError:
            raise
        except Exception as e:
            raise ExecutorError(f"{node.info.type} (line {node.info.line}): creating the leaf failed: "
                                f"{type(e).__name__}: {e}", node.info.line, node.info.path) from e
        if isinstance(impl, Leaf):
            return impl
        if callable(impl):
            return FunctionLeaf(node.info, ctx, impl)
        if all(hasattr(impl, m) for m in ("on_start", "on_running", "on_halted")):
            return impl
        raise ExecutorError(f"the factory of {node.info.type} returned {impl!r}, not a Leaf",
                            node.info.line, node.info.path)

    def _register(self, node: Node, pre, post):
        node.pre = pre
        node.post = post
        self.nodes.append(node)
        n = len(self.nodes)
        if n & 255 == 0:
            if self.max_nodes is not None and n > self.max_nodes:
                raise ExecutorError(f"the tree has more than {self.max_nodes:,} nodes: the simulator "
                                    "refuses trees that big (BT304)")
            self._check_deadline("build")

    def _check_deadline(self, phase: str) -> None:
        if self.deadline is not None and time.perf_counter() > self.deadline:
            what = "building the tree" if phase == "build" else "running the tree"
            raise WallTimeExceeded(f"the wall-time limit ran out while {what} ({len(self.nodes):,} nodes, "
                                   f"{self.ticks} ticks)", phase)

    def _parse_attr(self, src, attr, ntype, line):
        if src is None:
            return None
        try:
            return parse_script(src)
        except ScriptSyntaxError as e:
            raise ExecutorError(f"{ntype} (line {line}): the script in {attr} is not valid: {e}", line) from None

    def _build_subtree(self, el, info: NodeInfo, bb: Blackboard, stack, children_el) -> Node:
        doc = self.document
        line = info.line
        sid = el.get("ID")
        if not sid:
            raise ExecutorError(f"<SubTree> (line {line}) has no ID", line)
        if children_el:
            raise ExecutorError(f"<SubTree ID=\"{sid}\"> (line {line}) cannot have children", line)
        if sid not in doc.trees:
            raise ExecutorError(f"Can't find a tree with name: {sid} (SubTree at line {line})", line)
        if sid in stack:
            raise ExecutorError(f"recursive SubTree: {' -> '.join(stack + [sid])} (line {line})", line)
        info.tree_id = stack[-1] if stack else ""
        new_bb = Blackboard(parent=bb)
        remap: dict[str, str] = {}
        autoremap = False
        for k, v in info.attrs.items():
            if v == "{=}":
                v = "{" + k + "}"
            if k == "_autoremap":
                try:
                    autoremap = convert_from_string(v, "bool")
                except ValueError:
                    raise ExecutorError(f"SubTree (line {line}): _autoremap must be true or false, not '{v}'",
                                        line) from None
                continue
            if k in ("ID", "name") or k in RESERVED_ATTRS:
                continue
            remap[k] = v
        model = doc.subtree_models.get(sid)
        if model is not None:
            for pname, pm in model.ports.items():
                if pname not in remap and not autoremap:
                    if pm.default is None or pm.default == "":
                        raise ExecutorError(
                            f"In the <TreeNodesModel> the <Subtree ID=\"{sid}\"> is defining a mandatory port "
                            f"called [{pname}], but you are not remapping it (line {line})", line)
                    remap[pname] = pm.default
        new_bb.autoremap = bool(autoremap)
        for k, v in remap.items():
            if _is_pointer(v):
                new_bb.remap[k] = _strip_pointer(v)
            else:
                e = Entry(_literal_value(v), None, new_bb)
                e.seq = 1
                new_bb.entries[k] = e
        node = SubTreeNode(self, info, bb, doc.palette.get("SubTree"), {})
        pre = post = None
        attrs = info.attrs
        if any(a in attrs for a in _PRE):
            pre = tuple(self._parse_attr(attrs.get(a), a, "SubTree", line) for a in _PRE)
        if any(a in attrs for a in _POST):
            post = tuple(self._parse_attr(attrs.get(a), a, "SubTree", line) for a in _POST)
        self._register(node, pre, post)
        node.children.append(self._build_tree(doc.trees[sid], sid, new_bb, f"{info.path}/{sid}", stack + [sid]))
        return node

    # -- running ------------------------------------------------------------------
    def node(self, uid: int) -> Node:
        return self.nodes[uid - 1]

    def tick_once(self) -> Status:
        """One root tick (BT.CPP's tickExactlyOnce); a completed root is reset to IDLE."""
        self._wake = False
        self.ticks += 1
        try:
            st = self.root.execute_tick()
        except RecursionError:
            raise ExecutorError(_TOO_DEEP) from None
        if st is SUCCESS or st is FAILURE:
            self.root.reset_status()
        return st

    def halt(self) -> None:
        """BT.CPP's Tree::haltTree."""
        self.root.halt_node()
        for n in self.nodes:
            n.halt_node()
        self.root.reset_status()

    def run(self, step: Callable[[float], None] | None = None, dt: float = 0.1,
            max_time: float = 600.0, cancel: threading.Event | None = None,
            deadline: float | None = None) -> RunResult:
        """Tick until the root is not RUNNING; between ticks ``step(dt)`` then
        ``clock.advance(dt)``. Stops at ``max_time`` (halts, timed_out=True) or on
        ``cancel`` (halts, raises Cancelled); past ``deadline`` (perf_counter; default the
        executor's) halts and raises WallTimeExceeded."""
        if dt <= 0:
            raise ValueError("dt must be positive")
        if deadline is not None:
            self.deadline = deadline
        ticks = 0
        clock = self.clock
        while True:
            if cancel is not None and cancel.is_set():
                self.halt()
                raise Cancelled("simulation cancelled")
            self._between_ticks()
            st = self.tick_once()
            ticks += 1
            wakes = 0
            while st is RUNNING and self._wake and wakes < self.max_wakeups:
                if cancel is not None and cancel.is_set():
                    self.halt()
                    raise Cancelled("simulation cancelled")
                self._between_ticks()
                st = self.tick_once()
                ticks += 1
                wakes += 1
            if st is not RUNNING:
                return RunResult(st, clock.now, ticks, False)
            if clock.now + dt > max_time + _TIME_EPS:
                self.halt()
                return RunResult(RUNNING, clock.now, ticks, True)
            if step is not None:
                step(dt)
            clock.advance(dt)

    def _between_ticks(self) -> None:
        """The wall-clock deadline, and the records kept to max_records."""
        if self.deadline is not None and time.perf_counter() > self.deadline:
            try:
                self.halt()
            finally:
                self._check_deadline("run")
        if self.max_records is not None and len(self._log) - self._seen > max(4 * self.max_records, 65536):
            self._compact()

    def _compact(self) -> None:
        """Digest the log so far and keep the first and last records of the trace and the status changes
        (3/4 and 1/4 of max_records, what a report shows), dropping the middle."""
        self._digest()
        del self._log[:]
        self._seen = 0
        keep = self.max_records
        head, tail = keep * 3 // 4, keep - keep * 3 // 4
        for name, omitted in (("_trace", "trace_omitted"), ("_changes", "changes_omitted")):
            records = getattr(self, name)
            if len(records) > keep + tail:
                drop = len(records) - head - tail
                del records[head:head + drop]
                setattr(self, omitted, getattr(self, omitted) + drop)

    # -- reporting ----------------------------------------------------------------
    def _digest(self) -> None:
        log = self._log
        if self._seen == len(log):
            return
        trace, changes, open_, nodes = self._trace, self._changes, self._open, self.nodes
        by_value = _BY_VALUE
        # building many small objects: the cyclic collector has nothing to find here
        gc_on = gc.isenabled()
        gc.disable()
        try:
            self._digest_range(log, trace, changes, open_, nodes, by_value)
        finally:
            if gc_on:
                gc.enable()
        self._seen = len(log)

    def _digest_range(self, log, trace, changes, open_, nodes, by_value) -> None:
        for i in range(self._seen, len(log)):
            t, uid, prev, new = log[i]
            ev = open_.get(uid)
            if prev is None:  # SKIPPED: the node stays IDLE
                if ev is not None:  # a control that set itself RUNNING, then found all children skipped
                    ev.end, ev.status = t, SKIPPED
                    del open_[uid]
                else:
                    info = nodes[uid - 1].info
                    trace.append(TraceEvent(uid, info.path, info.type, info.name, info.line, t, t, SKIPPED,
                                            False, info.tree_id))
                continue
            st_prev, st_new = by_value[prev], by_value[new]
            changes.append((t, uid, st_prev, st_new))
            if st_new is IDLE:
                if ev is not None:  # reset while running: halted
                    ev.end, ev.status, ev.halted = t, IDLE, True
                    del open_[uid]
                continue
            if ev is None:
                info = nodes[uid - 1].info
                ev = TraceEvent(uid, info.path, info.type, info.name, info.line, t, None, st_new, False,
                                info.tree_id)
                trace.append(ev)
                open_[uid] = ev
            ev.status = st_new
            if st_new is SUCCESS or st_new is FAILURE:
                ev.end = t
                del open_[uid]

    @property
    def trace(self) -> list[TraceEvent]:
        """One TraceEvent per execution of a node, in order of start (see the module docstring)."""
        self._digest()
        return self._trace

    @property
    def status_changes(self) -> list[tuple[float, int, Status, Status]]:
        """(time, uid, previous, new) for every status change, like BT.CPP's StatusChangeLogger."""
        self._digest()
        return self._changes

    def clear_records(self) -> None:
        """Forget the trace and status changes recorded so far (long runs, benchmarks)."""
        self._digest()
        self._log.clear()
        self._trace = []
        self._changes = []
        self._seen = 0


def _literal_value(s: str):
    """A SubTree's constant remapping, typed as BT.CPP 4.10 stores it (int, then double, else string)."""
    if s and "." not in s and "e" not in s and "E" not in s and _INT_RE.match(s):
        return int(s)
    if s:
        try:
            if re.match(r"\s*[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?\s*$", s):
                return float(s)
        except ValueError:  # pragma: no cover
            pass
    return s
