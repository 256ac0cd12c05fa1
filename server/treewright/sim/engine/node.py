"""The instantiated tree's node (BT.CPP's TreeNode, tree_node.cpp): executeTick with the pre- and
post-condition scripts, status bookkeeping, halting, and the ports (getInput and setOutput through the
blackboard). Controls, decorators and leaves are its subclasses."""
from __future__ import annotations

from dataclasses import dataclass

from ...bt.palette import NodeModel
from ...bt.script import Script, ScriptError, to_bool
from ...bt.status import Status
from ...bt.values import convert_value, norm_type
from ...cancel import Cancelled
from .blackboard import MISSING, Blackboard, is_pointer, strip_pointer
from .errors import ExecutorError, PortError

IDLE, RUNNING, SUCCESS, FAILURE, SKIPPED = (
    Status.IDLE, Status.RUNNING, Status.SUCCESS, Status.FAILURE, Status.SKIPPED
)

#: the precondition and postcondition attributes, in the order they are checked
PRE_CONDITIONS = ("_failureIf", "_successIf", "_skipIf", "_while")
POST_CONDITIONS = ("_onSuccess", "_onFailure", "_post", "_onHalted")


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


# ---------------------------------------------------------------------------
# nodes

class Node:
    """One node of the instantiated tree (internal; leaves use LeafContext)."""

    __slots__ = ("ex", "uid", "info", "status", "children", "bb", "model", "raw", "pre", "post",
                 "__dict__")

    kind = "Action"
    #: the names of the ports the node reads (BT.CPP's providedPorts(); their types and defaults are the
    #: palette's, from schemas/builtins-v4.json for the built-ins)
    provided_ports: tuple[str, ...] = ()

    def __init__(self, ex, info: NodeInfo, bb: Blackboard, model: NodeModel | None,
                 raw: dict[str, str]):
        self.ex = ex  # the Executor that built it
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
        for idx, script in enumerate(self.pre):
            if script is None:
                continue
            if st is IDLE or st is SKIPPED:
                v = self._eval(script, PRE_CONDITIONS[idx])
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
            return MISSING
        t = self.port_type(port) if type_name is ... else type_name
        if raw == "{=}" or raw == "=":
            raw = "{" + port + "}"
        if is_pointer(raw):
            key = strip_pointer(raw)
            e = self.bb.get_entry(key)
            if e is None or e.value is None:
                if required:
                    raise PortError(
                        f"{self.info.type} (line {self.info.line}): input port [{port}] points to the "
                        f"blackboard entry [{key}], which is not set",
                        self.info.line, self.info.path,
                    )
                return MISSING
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
        if is_pointer(raw):
            return strip_pointer(raw)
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
        if v is MISSING:
            raise self.error(f"Missing parameter [{port}] in {node_name}")
        return v

    def error(self, msg: str) -> ExecutorError:
        return ExecutorError(f"{self.info.type} '{self.info.name}' (line {self.info.line}, "
                             f"{self.info.path}): {msg}", self.info.line, self.info.path)

    def __repr__(self):
        return f"<{self.info.path} {self.status.value}>"
