"""Cross-check the executor against real BehaviorTree.CPP (behaviortreepy, BT.CPP 4.8).

Random port-less trees (controls, decorators with built-in ports, scripted leaves,
Script nodes and pre/post-condition scripts on blackboard counters) are ticked N
times by both engines; the root status of every tick, the ordered log of leaf
callbacks (start / running / halted) and the final blackboard counters must agree.
A tree that BT.CPP refuses to load or that throws while ticking must make the
executor raise too.
"""
from __future__ import annotations

import random

import behaviortreepy as bt
import pytest

from treewright.bt.document import Document
from treewright.sim.executor import Executor, ExecutorError, Leaf, Status

N_TREES = 600
N_TICKS = 20
COUNTERS = ("c0", "c1", "c2", "c3")

_BT = {
    "SUCCESS": bt.NodeStatus.SUCCESS,
    "FAILURE": bt.NodeStatus.FAILURE,
    "RUNNING": bt.NodeStatus.RUNNING,
}


def initial() -> dict:
    return {**{c: 0 for c in COUNTERS}, "sw": "1"}


def esc(s: str) -> str:
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


class Gen:
    """A seeded generator of random BT.CPP 4 XML trees without user ports."""

    CONTROLS = ["Sequence", "AsyncSequence", "SequenceWithMemory", "Fallback", "AsyncFallback",
                "ReactiveSequence", "ReactiveFallback", "IfThenElse", "WhileDoElse", "Parallel",
                "ParallelAll", "Switch2"]
    DECORATORS = ["Inverter", "ForceSuccess", "ForceFailure", "KeepRunningUntilFailure", "Repeat",
                  "RetryUntilSuccessful", "RunOnce", "Precondition", "Timeout", "LoopInt"]
    # not here: SkipUnlessUpdated / WaitValueUpdate. BT.CPP 4.8's EntryUpdatedDecorator::halt()
    # does not halt its child (fixed in 4.10, which the executor follows); test_executor covers them.

    def __init__(self, seed: int):
        self.r = random.Random(seed)
        self.leaves: dict[str, tuple[bool, list[str]]] = {}  # name -> (sync, statuses)
        self.subtrees: list[str] = []

    def cond(self) -> str:
        c = self.r.choice(COUNTERS)
        op = self.r.choice(["<", ">=", "==", "!="])
        return esc(f"{c} {op} {self.r.randint(0, 4)}")

    def effect(self) -> str:
        c = self.r.choice(COUNTERS)
        if self.r.random() < 0.15:
            return f"sw := '{self.r.randint(0, 2)}'"
        return esc(self.r.choice([f"{c} += 1", f"{c} := {c} + 1", f"{c} = ({c} > 2) ? 0 : {c} + 1"]))

    def prepost(self) -> str:
        r = self.r
        out = []
        if r.random() < 0.12:
            out.append(f'_skipIf="{self.cond()}"')
        if r.random() < 0.06:
            out.append(f'_successIf="{self.cond()}"')
        if r.random() < 0.06:
            out.append(f'_failureIf="{self.cond()}"')
        if r.random() < 0.06:
            out.append(f'_while="{self.cond()}"')
        for a in ("_onSuccess", "_onFailure", "_post", "_onHalted"):
            if r.random() < 0.07:
                out.append(f'{a}="{self.effect()}"')
        return (" " + " ".join(out)) if out else ""

    def leaf(self) -> str:
        r = self.r
        k = r.random()
        if k < 0.08:
            return f"<AlwaysSuccess{self.prepost()}/>"
        if k < 0.13:
            return f"<AlwaysFailure{self.prepost()}/>"
        if k < 0.2:
            return f'<Script code="{self.effect()}"{self.prepost()}/>'
        if k < 0.25:
            return f'<ScriptCondition code="{self.cond()}"{self.prepost()}/>'
        if k < 0.27:
            return f'<WasEntryUpdated entry="{{{r.choice(COUNTERS)}}}"{self.prepost()}/>'
        if k < 0.29:
            return f'<SetBlackboard value="{r.randint(0, 3)}" output_key="{r.choice(COUNTERS)}"{self.prepost()}/>'
        name = f"L{len(self.leaves)}"
        sync = r.random() < 0.3
        choices = ["SUCCESS", "FAILURE"] if sync else ["SUCCESS", "FAILURE", "RUNNING", "RUNNING"]
        self.leaves[name] = (sync, [r.choice(choices) for _ in range(r.randint(1, 5))])
        return f"<{name}{self.prepost()}/>"

    def node(self, depth: int) -> str:
        r = self.r
        if depth <= 0 or r.random() < 0.3:
            return self.leaf()
        if r.random() < 0.08:
            sid = f"Sub{len(self.subtrees)}"
            self.subtrees.append("")
            body = self.node(depth - 1)
            self.subtrees[int(sid[3:])] = f'<BehaviorTree ID="{sid}">{body}</BehaviorTree>'
            if r.random() < 0.5:
                remap = ' _autoremap="true"'
            else:  # every key remapped, counters shuffled: c0 inside may be c2 outside
                outer = list(COUNTERS)
                r.shuffle(outer)
                remap = "".join(f' {a}="{{{b}}}"' for a, b in zip(COUNTERS, outer)) + ' sw="{sw}"'
            return f'<SubTree ID="{sid}"{remap}{self.prepost()}/>'
        if r.random() < 0.35:
            d = r.choice(self.DECORATORS)
            attrs = ""
            if d == "Repeat":
                attrs = f' num_cycles="{r.choice([1, 2, 3, -1])}"'
            elif d == "RetryUntilSuccessful":
                attrs = f' num_attempts="{r.choice([1, 2, 3, -1])}"'
            elif d == "RunOnce":
                attrs = f' then_skip="{r.choice(["true", "false"])}"'
            elif d == "Timeout":
                attrs = ' msec="600000"'  # never fires: BT.CPP's timer runs on wall time
            elif d == "LoopInt":
                q = ";".join(str(r.randint(0, 9)) for _ in range(r.randint(1, 3)))
                attrs = f' queue="{q}" value="{{lv}}" if_empty="{r.choice(["SUCCESS", "FAILURE", "SKIPPED"])}"'
            elif d in ("SkipUnlessUpdated", "WaitValueUpdate"):
                attrs = f' entry="{{{r.choice(COUNTERS)}}}"'
            elif d == "Precondition":
                attrs = f' if="{self.cond()}" else="{r.choice(["FAILURE", "SUCCESS", "SKIPPED"])}"'
            return f"<{d}{attrs}{self.prepost()}>{self.node(depth - 1)}</{d}>"
        c = r.choice(self.CONTROLS)
        if c in ("IfThenElse", "WhileDoElse"):
            n = r.choice([2, 3])
        elif c == "Switch2":
            n = 3
        else:
            n = r.randint(1, 4)
        kids = "".join(self.node(depth - 1) for _ in range(n))
        attrs = ""
        if c == "Parallel":
            attrs = f' success_count="{r.choice([-1, 1, 2, -2])}" failure_count="{r.choice([1, 2, -1])}"'
        elif c == "ParallelAll":
            attrs = f' max_failures="{r.choice([1, 2, -1, 0])}"'
        elif c == "Switch2":
            attrs = f' variable="{{sw}}" case_1="{r.randint(0, 2)}" case_2="{r.randint(0, 3)}"'
        return f"<{c}{attrs}{self.prepost()}>{kids}</{c}>"

    def tree(self) -> str:
        body = self.node(self.r.randint(1, 4))
        subs = "".join(self.subtrees)
        return (f'<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">{body}'
                f'</BehaviorTree>{subs}</root>')


def run_btcpp(xml: str, leaves, init: dict, ticks: int):
    log: list[tuple] = []
    pos = {name: 0 for name in leaves}
    f = bt.BehaviorTreeFactory()

    def nxt(name):
        sts = leaves[name][1]
        s = sts[pos[name] % len(sts)]
        pos[name] += 1
        return _BT[s]

    for name, (sync, _sts) in leaves.items():
        if sync:
            def tick(node, name=name):
                log.append((name, "tick"))
                return nxt(name)

            f.register_simple_action(name, tick)
        else:
            def start(node, name=name):
                log.append((name, "start"))
                return nxt(name)

            def running(node, name=name):
                log.append((name, "running"))
                return nxt(name)

            def halted(node, name=name):
                log.append((name, "halted"))

            f.register_simple_stateful_action(name, start, running, halted)
    bb = bt.Blackboard.create()
    for k, v in init.items():
        if isinstance(v, str):
            bb.set_string(k, v)
        else:
            bb.set_int(k, v)
    try:
        tree = f.create_tree_from_text(xml, bb)
    except Exception as e:  # BT.CPP refused the tree at load
        return ("load-error", str(e)), [], log, {}
    statuses = []
    for _ in range(ticks):
        try:
            statuses.append(tree.tick_exactly_once().name)
        except Exception as e:
            statuses.append("error")
            break
    if "error" not in statuses:
        tree.halt_tree()  # every _onHalted runs here too: the counters below include them
        log.append(("tree", "halted"))
    rb = tree.root_blackboard()
    counters = {}
    for k in init:
        try:
            counters[k] = rb.get_string(k) if isinstance(init[k], str) else rb.get_double(k)
        except Exception:
            counters[k] = None
    return None, statuses, list(log), counters


class LogLeaf(Leaf):
    def __init__(self, info, ctx, name, spec, log, pos):
        super().__init__(info, ctx)
        self.name, self.spec, self.log, self.pos = name, spec, log, pos
        self.sync = spec[0]

    def _next(self):
        sts = self.spec[1]
        s = sts[self.pos[self.name] % len(sts)]
        self.pos[self.name] += 1
        return Status(s)

    def on_start(self):
        self.log.append((self.name, "tick" if self.sync else "start"))
        return self._next()

    def on_running(self):
        self.log.append((self.name, "running"))
        return self._next()

    def on_halted(self):
        self.log.append((self.name, "halted"))


def run_ours(xml: str, leaves, init: dict, ticks: int):
    log: list[tuple] = []
    pos = {name: 0 for name in leaves}
    factories = {
        name: (lambda info, ctx, name=name, spec=spec: LogLeaf(info, ctx, name, spec, log, pos))
        for name, spec in leaves.items()
    }
    try:
        ex = Executor(Document(xml), factories, blackboard=dict(init))
    except ExecutorError as e:
        return ("load-error", str(e)), [], log, {}
    statuses = []
    for _ in range(ticks):
        try:
            statuses.append(ex.tick_once().value)
        except ExecutorError:
            statuses.append("error")
            break
    if "error" not in statuses:
        ex.halt()
        log.append(("tree", "halted"))
    counters = {}
    for k in init:
        v = ex.root_blackboard.get(k)
        counters[k] = None if v is None else (v if isinstance(v, str) else float(v))
    return None, statuses, list(log), counters


@pytest.mark.parametrize("chunk", range(6))
def test_random_trees_match_btcpp(chunk):
    per = N_TREES // 6
    compared = loaded = 0
    for seed in range(chunk * per, (chunk + 1) * per):
        g = Gen(seed)
        xml = g.tree()
        init = initial()
        ref = run_btcpp(xml, g.leaves, init, N_TICKS)
        got = run_ours(xml, g.leaves, init, N_TICKS)
        assert (ref[0] is None) == (got[0] is None), f"seed {seed}: load differs\n{xml}\nBT.CPP: {ref[0]}\nours: {got[0]}"
        if ref[0] is not None:
            continue
        loaded += 1
        assert got[1] == ref[1], f"seed {seed}: root statuses differ\n{xml}\nleaves {g.leaves}\nBT.CPP {ref[1]}\nours   {got[1]}"
        assert got[2] == ref[2], f"seed {seed}: leaf calls differ\n{xml}\nleaves {g.leaves}\nBT.CPP {ref[2]}\nours   {got[2]}"
        if "error" not in ref[1]:
            assert got[3] == ref[3], f"seed {seed}: counters differ\n{xml}\nBT.CPP {ref[3]}\nours {got[3]}"
        compared += 1
    # the generator must produce mostly loadable, non-trivial trees
    assert loaded >= per * 0.8
    assert compared >= per * 0.8


def test_generator_covers_the_interesting_cases():
    """The random set really contains RUNNING leaves, halts, skips and each control."""
    seen = set()
    halts = skips = subtrees = 0
    for seed in range(N_TREES):
        g = Gen(seed)
        xml = g.tree()
        for c in Gen.CONTROLS + Gen.DECORATORS:
            if f"<{c}" in xml:
                seen.add(c)
        _, statuses, log, _ = run_ours(xml, g.leaves, initial(), N_TICKS)
        halts += sum(1 for e in log if e[1] == "halted")
        skips += statuses.count("SKIPPED")
        subtrees += xml.count("<SubTree ")
    assert seen == set(Gen.CONTROLS + Gen.DECORATORS)
    assert subtrees > 20
    assert halts > 50
    assert skips > 5


def test_wall_clock_free_sleep_against_btcpp_zero():
    """Sleep msec=0 succeeds at once in both engines (the only Sleep BT.CPP runs without wall time)."""
    xml = '<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence><Sleep msec="0"/><AlwaysFailure/></Sequence></BehaviorTree></root>'
    ref = run_btcpp(xml, {}, {}, 1)
    got = run_ours(xml, {}, {}, 1)
    assert ref[1] == got[1] == ["FAILURE"]


LOAD_CASES = [
    "<ReactiveSequence><AsyncSequence><AlwaysSuccess/></AsyncSequence><AsyncSequence><AlwaysSuccess/></AsyncSequence></ReactiveSequence>",
    "<ReactiveSequence><AsyncSequence><AlwaysSuccess/></AsyncSequence><L0/></ReactiveSequence>",
    "<Inverter><AlwaysSuccess/><AlwaysSuccess/></Inverter>",
    "<Sequence></Sequence>",
    "<Sequence><FlyTo/></Sequence>",
    '<SubTree ID="Nowhere"/>',
    "<AlwaysSuccess><AlwaysSuccess/></AlwaysSuccess>",
    '<Script code="x := (1"/>',
    '<AlwaysSuccess _skipIf="1 +"/>',
    '<Repeat num_cycles="2" bogus="1"><AlwaysSuccess/></Repeat>',
    '<Sequence><Script code="k := 1"/><L0/></Sequence>',
]


@pytest.mark.parametrize("body", LOAD_CASES)
def test_load_time_verdicts_match_btcpp(body):
    xml = f'<root BTCPP_format="4"><BehaviorTree ID="Main">{body}</BehaviorTree></root>'
    leaves = {"L0": (True, ["SUCCESS"])}
    ref = run_btcpp(xml, leaves, {}, 1)
    got = run_ours(xml, leaves, {}, 1)
    assert (ref[0] is None) == (got[0] is None), f"BT.CPP: {ref[0]}\nours: {got[0]}"
    assert got[1] == ref[1]


# BT.CPP's Timeout, Delay and Sleep run on wall time: tick it about every PERIOD seconds of real time,
# and tick the executor at the same measured times on its simulated clock. The deadlines sit half a
# period away from the planned ticks. Marked slow: it takes seconds of wall time.
PERIOD = 0.2
TIMED_CASES = [
    ('<Timeout msec="500"><A/></Timeout>', {"A": (False, ["RUNNING"])}, 8),
    ('<Timeout msec="500"><A/></Timeout>', {"A": (False, ["RUNNING", "RUNNING", "SUCCESS"])}, 6),
    ('<Delay delay_msec="500"><AlwaysSuccess/></Delay>', {}, 8),
    ('<Sequence><Sleep msec="500"/><AlwaysFailure/></Sequence>', {}, 8),
    ('<ReactiveSequence><A/><Timeout msec="300"><B/></Timeout></ReactiveSequence>',
     {"A": (True, ["SUCCESS", "SUCCESS", "SUCCESS", "FAILURE"]), "B": (False, ["RUNNING"])}, 7),
]
# (not here: Delay delay_msec="0" - in BT.CPP the 0 ms timer races the tick that started it)


@pytest.mark.slow
@pytest.mark.parametrize("body,leaves,n", TIMED_CASES)
def test_timed_nodes_match_btcpp_on_wall_time(body, leaves, n):
    import time

    from treewright.sim.executor import Clock

    xml = f'<root BTCPP_format="4"><BehaviorTree ID="Main">{body}</BehaviorTree></root>'
    # BT.CPP, real time
    log: list[tuple] = []
    pos = {name: 0 for name in leaves}
    f = bt.BehaviorTreeFactory()
    for name, (sync, sts) in leaves.items():
        def nxt(name=name, sts=sts):
            s = sts[min(pos[name], len(sts) - 1)]
            pos[name] += 1
            return _BT[s]

        if sync:
            f.register_simple_action(name, lambda node, name=name, nxt=nxt: (log.append((name, "tick")), nxt())[1])
        else:
            f.register_simple_stateful_action(
                name,
                lambda node, name=name, nxt=nxt: (log.append((name, "start")), nxt())[1],
                lambda node, name=name, nxt=nxt: (log.append((name, "running")), nxt())[1],
                lambda node, name=name: log.append((name, "halted")),
            )
    tree = f.create_tree_from_text(xml)
    ref, when = [], []
    t0 = time.perf_counter()
    for k in range(n):
        while time.perf_counter() - t0 < k * PERIOD:
            time.sleep(0.001)
        when.append(time.perf_counter() - t0)  # the executor ticks at the same (measured) times
        ref.append(tree.tick_exactly_once().name)
    ref_log = list(log)
    # the executor, simulated time (sequence logic: no min() cycling difference, same rule as above)
    log.clear()
    for name in pos:
        pos[name] = 0

    class Timed(Leaf):
        def __init__(self, info, ctx):
            super().__init__(info, ctx)
            self.name = info.type
            self.sync = leaves[self.name][0]

        def _next(self, what):
            log.append((self.name, what))
            sts = leaves[self.name][1]
            s = sts[min(pos[self.name], len(sts) - 1)]
            pos[self.name] += 1
            return Status(s)

        def on_start(self):
            return self._next("tick" if self.sync else "start")

        def on_running(self):
            return self._next("running")

        def on_halted(self):
            log.append((self.name, "halted"))

    clock = Clock()
    ex = Executor(Document(xml), {name: Timed for name in leaves}, clock=clock)
    got = []
    for t in when:
        clock.advance(t - clock.now)
        got.append(ex.tick_once().value)
    assert got == ref
    assert log == ref_log
