"""BT.CPP's decorator nodes (src/decorators/): Inverter, ForceSuccess, ForceFailure,
KeepRunningUntilFailure, Repeat, RetryUntilSuccessful, Timeout, Delay, RunOnce, Precondition, the Loop
family, SkipUnlessUpdated, WaitValueUpdate, and SubTree (a decorator over the called tree's root).
DECORATORS maps each built-in ID to its class (SubTree is built by the executor)."""
from __future__ import annotations

from collections import deque

from ...bt.script import ScriptSyntaxError, parse_script
from ...bt.status import Status
from ...bt.values import convert_from_string
from .blackboard import MISSING, is_pointer, strip_pointer
from .clock import TIME_EPS
from .node import FAILURE, IDLE, RUNNING, SKIPPED, SUCCESS, Node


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
    provided_ports = ("num_cycles",)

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
    provided_ports = ("num_attempts",)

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
    provided_ports = ("msec",)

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
        elif (self.deadline is not None and now + TIME_EPS >= self.deadline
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
    provided_ports = ("delay_msec",)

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
        if now + TIME_EPS >= self.due:
            st = self.child.execute_tick()
            if st is SUCCESS or st is FAILURE:
                self.started = False
                self.reset_child()
            return st
        return RUNNING


class RunOnceNode(DecoratorNode):
    provided_ports = ("then_skip",)

    def __init__(self, *a):
        super().__init__(*a)
        self.already = False
        self.returned = IDLE

    def tick(self):
        skip = self.get_input("then_skip", required=False)
        skip = True if skip is MISSING else bool(skip)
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
    provided_ports = ("if", "else")

    def __init__(self, *a):
        super().__init__(*a)
        self.children_running = False
        self._script = None
        self._src = None
        src = self.raw.get("if")
        if src is not None and not is_pointer(src):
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
    provided_ports = ("queue", "if_empty", "value")
    elem_type = "std::string"

    def __init__(self, *a):
        super().__init__(*a)
        self.child_running = False
        self.static_queue = None
        self.current = None
        raw = self.raw.get("queue")
        if raw is not None and not is_pointer(raw) and raw not in ("{=}", "="):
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
            if st is MISSING:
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
    provided_ports = ("entry",)
    if_not_updated = SKIPPED

    def __init__(self, *a):
        super().__init__(*a)
        raw = self.raw.get("entry")
        if not raw:
            raise self.error("Missing port 'entry'")
        self.key = strip_pointer(raw) if is_pointer(raw) else raw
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
    provided_ports = ("_autoremap",)  # read by the executor, while remapping the SubTree's blackboard

    def tick(self):
        if self.status is IDLE:
            self.set_status(RUNNING)
        st = self.child.execute_tick()
        if st is SUCCESS or st is FAILURE:
            self.reset_child()
        return st


DECORATORS: dict[str, type[Node]] = {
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
