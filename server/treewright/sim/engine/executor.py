"""The executor (BT.CPP's BehaviorTreeFactory::createTreeFromText and Tree): builds the nodes of a
Document's <BehaviorTree> (attributes checked against the palette's ports, blackboard entries created
with the ports' types, SubTree blackboards remapped), ticks them (tickExactlyOnce, tickWhileRunning's
re-ticks, haltTree) within the size and wall-time bounds, and records the trace and the status changes.
The package docstring (treewright.sim.engine) says what it runs and how."""
from __future__ import annotations

import gc
import threading
import time
from dataclasses import dataclass
from typing import Any, Callable

from ...bt import types as BTT
from ...bt.document import Document, element_children, node_type
from ...bt.palette import RESERVED_ATTRS, NodeModel
from ...bt.script import ScriptSyntaxError, parse_script
from ...bt.status import Status
from ...bt.values import convert_from_string, norm_type
from ...cancel import Cancelled
from ...check.size import MAX_TREE_NODES, Sizes
from .blackboard import Blackboard, Entry, is_pointer, literal_value, strip_pointer
from .clock import TIME_EPS, Clock
from .controls import CONTROLS
from .decorators import DECORATORS, SubTreeNode
from .errors import ExecutorError, WallTimeExceeded
from .leaves import (BUILTIN_ACTIONS, BUILTIN_CONDITIONS, BUILTIN_LEAVES, ConstLeaf, FunctionLeaf, Leaf, LeafContext,
                     LeafNode)
from .node import FAILURE, IDLE, POST_CONDITIONS, PRE_CONDITIONS, RUNNING, SKIPPED, SUCCESS, Node, NodeInfo

_BY_VALUE = {s.value: s for s in Status}
_NOT_PORTS = RESERVED_ATTRS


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


BUILTIN_NAMES = frozenset(CONTROLS) | frozenset(DECORATORS) | frozenset(BUILTIN_LEAVES) | {"SubTree"}


def builtin_nodes() -> dict[str, tuple[str, tuple[str, ...]]]:
    """Each built-in node ID the executor runs -> (its category, the names of the ports its class reads):
    what schemas/builtins-v4.json declares (test/sim/test_builtins_match_schema.py holds them to it)."""
    tables = (("Control", CONTROLS), ("Decorator", DECORATORS), ("Action", BUILTIN_ACTIONS),
              ("Condition", BUILTIN_CONDITIONS), ("SubTree", {"SubTree": SubTreeNode}))
    return {nid: (category, cls.provided_ports) for category, table in tables for nid, cls in table.items()}


# ---------------------------------------------------------------------------
# the executor

_TOO_DEEP = ("the tree nests too deep to simulate here (nodes inside SubTrees inside nodes, a few hundred levels "
             "in all: Python's recursion limit): flatten it, or call fewer SubTrees inside each other")


class Executor:
    """Instantiate a tree of a Document and tick it (see the docstring of treewright.sim.engine)."""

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
        builtin = ntype in CONTROLS or ntype in DECORATORS or ntype in BUILTIN_LEAVES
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
                if pm.direction == "output" and not is_pointer(pm.default) and pm.default not in ("{=}", "="):
                    continue
                raw[pname] = pm.default
        # blackboard entries for remapped ports get the port's type (BT.CPP creates them at load)
        for pname, rv in raw.items():
            if rv in ("{=}", "="):
                key = pname
            elif is_pointer(rv):
                key = strip_pointer(rv)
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
        if any(a in attrs for a in PRE_CONDITIONS):
            pre = tuple(self._parse_attr(attrs.get(a), a, ntype, line) for a in PRE_CONDITIONS)
        if any(a in attrs for a in POST_CONDITIONS):
            post = tuple(self._parse_attr(attrs.get(a), a, ntype, line) for a in POST_CONDITIONS)

        if ntype in CONTROLS and custom is None:
            node = CONTROLS[ntype](self, info, bb, model, raw)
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
        if ntype in DECORATORS and custom is None:
            if len(children_el) != 1:
                raise ExecutorError(f"The node '{ntype}' (line {line}) must have exactly 1 child", line)
            node = DECORATORS[ntype](self, info, bb, model, raw)
            self._register(node, pre, post)
            node.children.append(self._build(children_el[0], tree_id, bb, path, 0, stack))
            return node
        if model.category in ("Control", "Decorator") and custom is None:  # pragma: no cover
            raise ExecutorError(f"{model.category} {ntype} (line {line}) has no implementation", line)
        if children_el:
            raise ExecutorError(f"The node '{ntype}' (line {line}) is a leaf and cannot have children", line)
        node = LeafNode(self, info, bb, model, raw)
        self._register(node, pre, post)
        factory = custom if custom is not None else BUILTIN_LEAVES[ntype]
        node.impl = self._make_leaf(factory, node)
        node.sync = bool(getattr(node.impl, "sync", False))
        return node

    def _make_leaf(self, factory, node: LeafNode) -> Leaf:
        if isinstance(factory, Status):
            st = factory
            return ConstLeaf(node.info, LeafContext(node), st)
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
            if is_pointer(v):
                new_bb.remap[k] = strip_pointer(v)
            else:
                e = Entry(literal_value(v), None, new_bb)
                e.seq = 1
                new_bb.entries[k] = e
        node = SubTreeNode(self, info, bb, doc.palette.get("SubTree"), {})
        pre = post = None
        attrs = info.attrs
        if any(a in attrs for a in PRE_CONDITIONS):
            pre = tuple(self._parse_attr(attrs.get(a), a, "SubTree", line) for a in PRE_CONDITIONS)
        if any(a in attrs for a in POST_CONDITIONS):
            post = tuple(self._parse_attr(attrs.get(a), a, "SubTree", line) for a in POST_CONDITIONS)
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
            if clock.now + dt > max_time + TIME_EPS:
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
