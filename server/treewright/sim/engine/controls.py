"""BT.CPP's control nodes (src/controls/): the Sequence and Fallback families (with memory, async,
reactive), IfThenElse, WhileDoElse, Parallel, ParallelAll, TryCatch and SwitchN. CONTROLS maps each
built-in ID to its class."""
from __future__ import annotations

import math

from ...bt.values import format_value
from .blackboard import INT_RE, MISSING
from .node import FAILURE, IDLE, RUNNING, SKIPPED, SUCCESS, Node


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
    provided_ports = ("success_count", "failure_count")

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
    provided_ports = ("max_failures",)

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
    provided_ports = ("catch_on_halt",)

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
        return int(s) if INT_RE.match(s) else None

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
    """BT.CPP's SwitchNode<NUM_CASES>: switch_node(n) is the class of SwitchN."""

    cases = 0  # the number of cases, set by the class of each SwitchN

    def __init__(self, *a):
        super().__init__(*a)
        self.running_child = -1

    def halt(self):
        self.running_child = -1
        ControlNode.halt(self)

    def tick(self):
        if len(self.children) != self.cases + 1:
            raise self.error("Wrong number of children in SwitchNode; must be (num_cases + default)")
        match = self.cases
        var = self.get_input("variable", required=False, type_name="std::string")
        if var is not MISSING:
            var = format_value(var)
            for i in range(self.cases):
                val = self.get_input(f"case_{i + 1}", required=False, type_name="std::string")
                if val is not MISSING and _switch_equal(var, format_value(val), self.bb.enums):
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


def switch_node(cases: int) -> type[SwitchNode]:
    """The class of Switch<cases>, with its ports (variable, case_1 ... case_<cases>)."""
    ports = ("variable",) + tuple(f"case_{i}" for i in range(1, cases + 1))
    return type(f"Switch{cases}Node", (SwitchNode,), {"cases": cases, "provided_ports": ports, "__module__": __name__})


CONTROLS: dict[str, type[Node]] = {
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
    CONTROLS[f"Switch{_n}"] = switch_node(_n)
