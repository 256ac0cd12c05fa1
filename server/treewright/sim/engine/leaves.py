"""Leaves: the interface user leaves implement (Leaf, with a LeafContext; scripted_leaf and
function_leaf for tests), LeafNode (a leaf of the tree, palette- or world-backed, with BT.CPP's
StatefulActionNode / SyncActionNode rules), and the built-in actions and conditions (src/actions/,
src/conditions/: AlwaysSuccess, AlwaysFailure, Script, ScriptCondition, SetBlackboard,
UnsetBlackboard, Sleep, WasEntryUpdated). BUILTIN_ACTIONS and BUILTIN_CONDITIONS map each built-in ID to
its implementation (BUILTIN_LEAVES: both)."""
from __future__ import annotations

from ...bt.script import ScriptError, ScriptSyntaxError, assign_value, parse_script, to_bool
from ...bt.status import Status
from ...bt.values import STRING_TYPES, convert_from_string, format_value
from .blackboard import MISSING, is_pointer, strip_pointer
from .clock import TIME_EPS
from .errors import ExecutorError
from .node import FAILURE, IDLE, RUNNING, SUCCESS, Node, NodeInfo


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
        return default if v is MISSING else v

    def has_input(self, port: str) -> bool:
        return self._node.get_input(port, required=False) is not MISSING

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
        self.statuses = [as_status(s) for s in statuses] or [SUCCESS]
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


def as_status(v) -> Status:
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


# ---------------------------------------------------------------------------
# the leaves of the tree

class LeafNode(Node):
    """A user leaf (or a built-in one) with BT.CPP's StatefulActionNode / SyncActionNode rules."""

    def __init__(self, *a, impl=None):
        super().__init__(*a)
        self.impl = impl
        self.sync = bool(getattr(impl, "sync", False))

    def tick(self):
        impl = self.impl
        if self.sync:
            st = as_status(impl.on_start())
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
        st = st if st.__class__ is Status else as_status(st)
        if st is IDLE:
            raise self.error("on_start()/on_running() must not return IDLE")
        return st

    def halt(self):
        if self.status is RUNNING:
            self.impl.on_halted()
        self.reset_status()


# the built-in leaves name the ports they read in provided_ports, as the node classes do

class ConstLeaf(Leaf):
    sync = True
    provided_ports: tuple[str, ...] = ()

    def __init__(self, info, ctx, status):
        super().__init__(info, ctx)
        self.st = status

    def on_start(self):
        return self.st


class AlwaysSuccessLeaf(ConstLeaf):
    def __init__(self, info, ctx):
        super().__init__(info, ctx, SUCCESS)


class AlwaysFailureLeaf(ConstLeaf):
    def __init__(self, info, ctx):
        super().__init__(info, ctx, FAILURE)


class ScriptLeaf(Leaf):
    sync = True
    provided_ports = ("code",)
    condition = False

    def __init__(self, info, ctx):
        super().__init__(info, ctx)
        self._src = None
        self._script = None
        raw = ctx._node.raw.get("code")
        if raw is not None and not is_pointer(raw):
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


class ScriptConditionLeaf(ScriptLeaf):
    condition = True


class SetBlackboardLeaf(Leaf):
    sync = True
    provided_ports = ("value", "output_key")

    def on_start(self):
        node = self.ctx._node
        key = node.get_input("output_key", required=False, type_name="std::string")
        if key is MISSING:  # BT.CPP reads output_key with getInput: "{k}" means the key named by k
            raise node.error("missing port [output_key]")
        key = format_value(key)
        value_raw = node.raw.get("value")
        if value_raw is None:
            raise node.error("missing port [value]")
        bb = node.bb
        dst = bb.get_entry(key)
        if is_pointer(value_raw):
            src = bb.get_entry(strip_pointer(value_raw))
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


class UnsetBlackboardLeaf(Leaf):
    sync = True
    provided_ports = ("key",)

    def on_start(self):
        node = self.ctx._node
        key = node.required("key", "UnsetBlackboard")
        node.bb.unset(str(key))
        return SUCCESS


class SleepLeaf(Leaf):
    provided_ports = ("msec",)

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
        if self.due is not None and self.ctx.now + TIME_EPS >= self.due:
            self.due = None
            return SUCCESS
        return RUNNING

    def on_halted(self):
        self.due = None


class WasEntryUpdatedLeaf(Leaf):
    sync = True
    provided_ports = ("entry",)

    def __init__(self, info, ctx):
        super().__init__(info, ctx)
        raw = ctx._node.raw.get("entry")
        if not raw:
            raise ctx._node.error("Missing port 'entry'")
        self.key = strip_pointer(raw) if is_pointer(raw) else raw
        self.seq = 0

    def on_start(self):
        e = self.ctx._node.bb.get_entry(self.key)
        if e is None:
            return FAILURE
        prev, self.seq = self.seq, e.seq
        return SUCCESS if prev != e.seq else FAILURE


BUILTIN_ACTIONS: dict[str, type[Leaf]] = {
    "AlwaysSuccess": AlwaysSuccessLeaf,
    "AlwaysFailure": AlwaysFailureLeaf,
    "Script": ScriptLeaf,
    "SetBlackboard": SetBlackboardLeaf,
    "UnsetBlackboard": UnsetBlackboardLeaf,
    "Sleep": SleepLeaf,
}
BUILTIN_CONDITIONS: dict[str, type[Leaf]] = {
    "ScriptCondition": ScriptConditionLeaf,
    "WasEntryUpdated": WasEntryUpdatedLeaf,
}
BUILTIN_LEAVES: dict[str, type[Leaf]] = {**BUILTIN_ACTIONS, **BUILTIN_CONDITIONS}
