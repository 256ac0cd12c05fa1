"""Executor semantics per node type (BT.CPP 4 rules), ports, SubTree, clock, trace, run loop."""
from __future__ import annotations

import threading

import pytest

from treewright.bt.document import Document
from treewright.bt.palette import NodeModel, Palette, PortModel
from treewright.cancel import Cancelled
from treewright.sim.executor import (
    Clock,
    Executor,
    ExecutorError,
    Leaf,
    PortError,
    Status,
    function_leaf,
    scripted_leaf,
)

S, F, R, K, I = Status.SUCCESS, Status.FAILURE, Status.RUNNING, Status.SKIPPED, Status.IDLE


def tree(body: str, extra: str = "") -> str:
    return f'<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">{body}</BehaviorTree>{extra}</root>'


def make(body, leaves=None, extra="", palette=None, **kw):
    return Executor(Document(tree(body, extra), palette), leaves or {}, **kw)


def ticks(ex, n):
    return [ex.tick_once() for _ in range(n)]


class Log:
    """Scripted leaves that record ticks and halts by name."""

    def __init__(self, **specs):
        self.events: list[tuple[str, str]] = []
        self.specs = specs

    def factories(self):
        out = {}
        for name, statuses in self.specs.items():
            out[name] = self._factory(name, statuses)
        return out

    def _factory(self, name, statuses):
        log = self.events

        class L(Leaf):
            def __init__(self, info, ctx):
                super().__init__(info, ctx)
                self.i = 0

            def _next(self, what):
                log.append((name, what))
                s = statuses[min(self.i, len(statuses) - 1)]
                self.i += 1
                return s

            def on_start(self):
                return self._next("start")

            def on_running(self):
                return self._next("run")

            def on_halted(self):
                log.append((name, "halt"))

        return L

    def names(self):
        return [n for n, _ in self.events]


# ---------------------------------------------------------------- controls

def test_sequence_restarts_on_failure_and_keeps_index_on_running():
    log = Log(A=[S], B=[R, F, R, S], C=[S])
    ex = make("<Sequence><A/><B/><C/></Sequence>", log.factories())
    assert ticks(ex, 2) == [R, F]
    assert log.events == [("A", "start"), ("B", "start"), ("B", "run")]
    log.events.clear()
    assert ticks(ex, 2) == [R, S]  # restarted from A (B keeps its own script position)
    assert log.events == [("A", "start"), ("B", "start"), ("B", "run"), ("C", "start")]


def test_sequence_with_memory_keeps_index_on_failure():
    log = Log(A=[S], B=[F, S])
    ex = make("<SequenceWithMemory><A/><B/></SequenceWithMemory>", log.factories())
    # A succeeds synchronously: SequenceWithMemory yields (wake-up) before B
    assert ticks(ex, 3) == [R, F, S]
    assert log.names() == ["A", "B", "B"]  # A not re-run after B failed


def test_async_sequence_yields_after_each_child():
    ex = make("<AsyncSequence><AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/></AsyncSequence>")
    assert ticks(ex, 3) == [R, R, S]
    plain = make("<Sequence><AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/></Sequence>")
    assert plain.tick_once() == S


def test_fallback_and_async_fallback():
    log = Log(A=[F], B=[S])
    assert make("<Fallback><A/><B/></Fallback>", log.factories()).tick_once() == S
    ex = make("<AsyncFallback><AlwaysFailure/><AlwaysFailure/></AsyncFallback>")
    assert ticks(ex, 2) == [R, F]


def test_reactive_sequence_reticks_condition_and_halts_running_child():
    cond = iter([S, S, F])
    log = Log(Act=[R])
    leaves = {"Cond": function_leaf(lambda ctx: next(cond)), **log.factories()}
    ex = make("<ReactiveSequence><Cond/><Act/></ReactiveSequence>", leaves)
    assert ticks(ex, 3) == [R, R, F]
    assert log.events == [("Act", "start"), ("Act", "run"), ("Act", "halt")]


def test_reactive_fallback_halts_running_child_when_earlier_succeeds():
    cond = iter([F, S])
    log = Log(Act=[R])
    ex = make("<ReactiveFallback><Cond/><Act/></ReactiveFallback>",
              {"Cond": function_leaf(lambda ctx: next(cond)), **log.factories()})
    assert ticks(ex, 2) == [R, S]
    assert log.events == [("Act", "start"), ("Act", "halt")]


def test_reactive_sequence_with_two_async_sequences_is_rejected():
    with pytest.raises(ExecutorError, match="more than one async child"):
        make("<ReactiveSequence><AsyncSequence><AlwaysSuccess/></AsyncSequence>"
             "<AsyncSequence><AlwaysSuccess/></AsyncSequence></ReactiveSequence>")
    make("<ReactiveSequence><AsyncSequence><AlwaysSuccess/></AsyncSequence><AlwaysSuccess/></ReactiveSequence>")


@pytest.mark.parametrize(
    "attrs,specs,expected",
    [
        ('success_count="-1" failure_count="1"', [[S], [R, S]], [R, S]),  # all must succeed
        ('success_count="1" failure_count="1"', [[R, S], [S]], [S]),
        ('success_count="2" failure_count="2"', [[F], [R, S], [S]], [R, S]),
        ('success_count="-2" failure_count="1"', [[S], [R], [S]], [S]),  # all but one
        ('success_count="3" failure_count="1"', [[S], [R, F], [S]], [R, F]),  # can no longer succeed
    ],
)
def test_parallel_thresholds(attrs, specs, expected):
    log = Log(**{f"P{i}": s for i, s in enumerate(specs)})
    kids = "".join(f"<P{i}/>" for i in range(len(specs)))
    ex = make(f"<Parallel {attrs}>{kids}</Parallel>", log.factories())
    assert ticks(ex, len(expected)) == expected


def test_parallel_halts_running_children_on_completion():
    log = Log(A=[S], B=[R])
    ex = make('<Parallel success_count="1" failure_count="1"><B/><A/></Parallel>', log.factories())
    assert ex.tick_once() == S
    assert ("B", "halt") in log.events


def test_parallel_impossible_threshold_raises_at_tick():
    ex = make('<Parallel success_count="3"><AlwaysSuccess/></Parallel>')
    with pytest.raises(ExecutorError, match="Can never succeed"):
        ex.tick_once()


def test_parallel_all_counts_failures():
    log = Log(A=[F], B=[R, S], C=[F])
    ex = make('<ParallelAll max_failures="2"><A/><B/><C/></ParallelAll>', log.factories())
    assert ticks(ex, 2) == [R, F]
    log2 = Log(A=[F], B=[R, S], C=[S])
    ex = make('<ParallelAll max_failures="2"><A/><B/><C/></ParallelAll>', log2.factories())
    assert ticks(ex, 2) == [R, S]


def test_if_then_else_and_while_do_else():
    assert make("<IfThenElse><AlwaysSuccess/><AlwaysFailure/><AlwaysSuccess/></IfThenElse>").tick_once() == F
    assert make("<IfThenElse><AlwaysFailure/><AlwaysFailure/><AlwaysSuccess/></IfThenElse>").tick_once() == S
    assert make("<IfThenElse><AlwaysFailure/><AlwaysSuccess/></IfThenElse>").tick_once() == F
    cond = iter([S, F])
    log = Log(Do=[R], Else=[R])
    ex = make("<WhileDoElse><C/><Do/><Else/></WhileDoElse>",
              {"C": function_leaf(lambda ctx: next(cond)), **log.factories()})
    assert ticks(ex, 2) == [R, R]
    assert log.events == [("Do", "start"), ("Do", "halt"), ("Else", "start")]
    with pytest.raises(ExecutorError, match="2 or 3 children"):
        make("<IfThenElse><AlwaysSuccess/></IfThenElse>").tick_once()


def test_try_catch_runs_catch_and_returns_failure():
    log = Log(T1=[S], T2=[F], Catch=[R, S])
    ex = make("<TryCatch><T1/><T2/><Catch/></TryCatch>", log.factories())
    assert ticks(ex, 2) == [R, F]
    assert log.names() == ["T1", "T2", "Catch", "Catch"]
    assert make("<TryCatch><AlwaysSuccess/><AlwaysFailure/></TryCatch>").tick_once() == S


def test_try_catch_catch_on_halt():
    log = Log(T=[R], Catch=[S])
    ex = make('<TryCatch catch_on_halt="true"><T/><Catch/></TryCatch>', log.factories())
    assert ex.tick_once() == R
    ex.halt()
    assert log.events == [("T", "start"), ("T", "halt"), ("Catch", "start")]
    log2 = Log(T=[R], Catch=[S])
    ex = make("<TryCatch><T/><Catch/></TryCatch>", log2.factories())
    ex.tick_once()
    ex.halt()
    assert ("Catch", "start") not in log2.events


def test_switch_selects_case_and_default():
    body = ('<Switch3 variable="{v}" case_1="1" case_2="red" case_3="2.5">'
            '<A/><B/><C/><D/></Switch3>')
    for v, picked in [("1", "A"), ("01", "A"), ("red", "B"), ("2.50", "C"), ("blue", "D")]:
        log = Log(A=[S], B=[S], C=[S], D=[S])
        make(body, log.factories(), blackboard={"v": v}).tick_once()
        assert log.names() == [picked], v
    with pytest.raises(ExecutorError, match="Wrong number of children"):
        make('<Switch2 variable="x" case_1="a" case_2="b"><A/><B/></Switch2>',
             Log(A=[S], B=[S]).factories()).tick_once()


def test_switch_halts_previous_branch_when_variable_changes():
    log = Log(A=[R], B=[R])
    ex = make('<Switch2 variable="{v}" case_1="a" case_2="b"><A/><B/><AlwaysFailure/></Switch2>',
              log.factories(), blackboard={"v": "a"})
    ex.tick_once()
    ex.root_blackboard.set("v", "b")
    ex.tick_once()
    assert log.events == [("A", "start"), ("A", "halt"), ("B", "start")]


def test_skipped_children_and_all_skipped():
    ex = make('<Sequence><AlwaysFailure _skipIf="true"/><AlwaysSuccess/></Sequence>')
    assert ex.tick_once() == S
    ex = make('<Sequence><AlwaysFailure _skipIf="true"/><AlwaysFailure _skipIf="1"/></Sequence>')
    assert ex.tick_once() == K
    ex = make('<Fallback><AlwaysSuccess _skipIf="true"/></Fallback>')
    assert ex.tick_once() == K


# ---------------------------------------------------------------- decorators

def test_inverter_force_and_keep_running():
    assert make("<Inverter><AlwaysSuccess/></Inverter>").tick_once() == F
    assert make("<Inverter><AlwaysFailure/></Inverter>").tick_once() == S
    assert make("<ForceSuccess><AlwaysFailure/></ForceSuccess>").tick_once() == S
    assert make("<ForceFailure><AlwaysSuccess/></ForceFailure>").tick_once() == F
    log = Log(A=[S, S, F])
    ex = make("<KeepRunningUntilFailure><A/></KeepRunningUntilFailure>", log.factories())
    assert ticks(ex, 3) == [R, R, F]


def test_repeat_and_retry():
    calls = []
    ex = make('<Repeat num_cycles="3"><A/></Repeat>', {"A": scripted_leaf(["RUNNING", "SUCCESS"], log=calls)})
    assert ticks(ex, 4) == [R, R, R, S]  # A runs to success 3 times (RUNNING then SUCCESS each time)
    assert len(calls) == 6
    ex = make('<Repeat num_cycles="3"><AlwaysSuccess/></Repeat>')
    assert ticks(ex, 3) == [R, R, S]  # a child that completes at once: Repeat yields (wake-up)
    ex = make('<Repeat num_cycles="2"><AlwaysFailure/></Repeat>')
    assert ex.tick_once() == F
    log = Log(A=[F, F, S])
    ex = make('<RetryUntilSuccessful num_attempts="3"><A/></RetryUntilSuccessful>', log.factories())
    assert ticks(ex, 3) == [R, R, S]
    ex = make('<RetryUntilSuccessful num_attempts="2"><AlwaysFailure/></RetryUntilSuccessful>')
    assert ticks(ex, 2) == [R, F]
    with pytest.raises(ExecutorError, match=r"Missing parameter \[num_attempts\]"):
        make("<RetryUntilSuccessful><AlwaysFailure/></RetryUntilSuccessful>").tick_once()


def test_timeout_on_sim_clock_halts_child():
    log = Log(A=[R])
    clock = Clock()
    ex = make('<Timeout msec="300"><A/></Timeout>', log.factories(), clock=clock)
    statuses = []
    for _ in range(5):
        statuses.append(ex.tick_once())
        clock.advance(0.1)
    assert statuses == [R, R, R, F, R]  # fails at t=0.3, then starts over
    assert ("A", "halt") in log.events
    # a child that finishes in time is not affected
    log = Log(A=[R, S])
    clock = Clock()
    ex = make('<Timeout msec="300"><A/></Timeout>', log.factories(), clock=clock)
    assert ex.tick_once() == R
    clock.advance(0.2)
    assert ex.tick_once() == S


def test_delay_and_sleep_use_sim_clock():
    clock = Clock()
    ex = make('<Delay delay_msec="250"><AlwaysSuccess/></Delay>', clock=clock)
    out = []
    for _ in range(4):
        out.append(ex.tick_once())
        clock.advance(0.1)
    assert out == [R, R, R, S]
    r = make('<Sleep msec="1500"/>').run(dt=0.5)
    assert r.status == S and r.time == pytest.approx(1.5)
    assert make('<Sleep msec="0"/>').tick_once() == S


def test_run_once():
    log = Log(A=[S])
    ex = make("<RunOnce><A/></RunOnce>", log.factories())
    assert ticks(ex, 3) == [S, K, K]
    ex = make('<RunOnce then_skip="false"><AlwaysFailure/></RunOnce>')
    assert ticks(ex, 2) == [F, F]


def test_precondition_decorator():
    ex = make('<Precondition if="x &gt; 1" else="SKIPPED"><AlwaysFailure/></Precondition>', blackboard={"x": 0})
    assert ex.tick_once() == K
    ex.root_blackboard.set("x", 5)
    assert ex.tick_once() == F


def test_loop_literal_queue_outputs_each_value():
    seen = []
    leaves = {"Use": function_leaf(lambda ctx: seen.append(ctx.get_input("v")) or True)}
    pal = Palette("4", [NodeModel("Use", "Action", {"v": PortModel("v", "input", "int")})])
    ex = make('<LoopInt queue="1;2;3" value="{n}"><Use v="{n}"/></LoopInt>', leaves, palette=pal)
    assert ticks(ex, 4) == [R, R, R, S]
    assert seen == [1, 2, 3]
    # the static queue starts again after completion
    assert ticks(ex, 1) == [R] and seen[-1] == 1


def test_loop_blackboard_queue_is_consumed_and_if_empty():
    from collections import deque

    q = deque(["a", "b"])
    ex = make('<LoopString queue="{q}" value="{s}" if_empty="FAILURE"><AlwaysSuccess/></LoopString>',
              blackboard={"q": q})
    assert ticks(ex, 3) == [R, R, F]
    assert len(q) == 0 and ex.root_blackboard["s"] == "b"
    ex = make('<LoopDouble queue="{q}" value="{d}"><AlwaysFailure/></LoopDouble>', blackboard={"q": "0.5;1.5"})
    assert ex.tick_once() == F and ex.root_blackboard["d"] == 0.5


def test_skip_unless_updated_and_wait_value_update():
    ex = make('<Sequence><Script code="k := 1"/><SkipUnlessUpdated entry="k"><AlwaysFailure/></SkipUnlessUpdated>'
              '</Sequence>')
    assert ex.tick_once() == F  # updated since last look: ticks the child
    ex2 = make('<SkipUnlessUpdated entry="{k}"><AlwaysFailure/></SkipUnlessUpdated>', blackboard={"k": 1})
    assert ticks(ex2, 2) == [F, K]
    ex3 = make('<WaitValueUpdate entry="{k}"><AlwaysSuccess/></WaitValueUpdate>', blackboard={"k": 1})
    assert ticks(ex3, 2) == [S, R]
    ex3.root_blackboard.set("k", 2)
    assert ex3.tick_once() == S


# ---------------------------------------------------------------- leaves, scripts, blackboard

def test_script_setblackboard_unset_and_was_entry_updated():
    ex = make('<Sequence><Script code="a := 2; b := a * 3"/><SetBlackboard value="hello" output_key="msg"/>'
              '<SetBlackboard value="{b}" output_key="c"/><UnsetBlackboard key="a"/>'
              '<WasEntryUpdated entry="msg"/></Sequence>')
    assert ex.tick_once() == S
    bb = ex.root_blackboard
    # value="{b}" declares b as a std::string port (as in BT.CPP): the script's 6.0 is stored as text
    assert bb["b"] == "6.000000" and bb["msg"] == "hello" and bb["c"] == "6.000000" and "a" not in bb
    # output_key="{k}" names the key through the entry k, like BT.CPP's getInput
    ex = make('<Sequence><SetBlackboard value="7" output_key="{k}"/></Sequence>', blackboard={"k": "dest"})
    assert ex.tick_once() == S and ex.root_blackboard["dest"] == "7"
    with pytest.raises(ExecutorError, match=r"missing port \[output_key\]"):
        make('<SetBlackboard value="7" output_key="{k}"/>').tick_once()
    assert make('<ScriptCondition code="1 &gt; 2"/>').tick_once() == F
    assert make('<WasEntryUpdated entry="nothing"/>').tick_once() == F


def test_script_error_is_reported_with_line():
    ex = make('<Sequence>\n<Script code="x = 1"/></Sequence>')
    with pytest.raises(ExecutorError, match=r"line 2.*doesn't exist"):
        ex.tick_once()
    with pytest.raises(ExecutorError, match="not valid"):
        make('<AlwaysSuccess _skipIf="1 +"/>')


def test_pre_and_post_conditions_order():
    body = ('<Sequence>'
            '<AlwaysSuccess _failureIf="f" _successIf="s" _onSuccess="log := log .. \'S\'" '
            '_onFailure="log := log .. \'F\'" _post="log := log .. \'P\'"/>'
            '</Sequence>')
    for f, s, expected_status, expected_log in [(1, 1, F, "FP"), (0, 1, S, "SP"), (0, 0, S, "SP")]:
        ex = make(body, blackboard={"f": f, "s": s, "log": ""})
        assert ex.tick_once() == expected_status
        assert ex.root_blackboard["log"] == expected_log


def test_while_precondition_halts_running_node():
    log = Log(A=[R])
    ex = make('<Sequence><A _while="go" _onHalted="h := 1"/></Sequence>', log.factories(),
              blackboard={"go": 1, "h": 0})
    assert ex.tick_once() == R
    ex.root_blackboard.set("go", 0)
    assert ex.tick_once() == K
    assert log.events == [("A", "start"), ("A", "halt")]
    assert ex.root_blackboard["h"] == 1


def test_skip_if_only_checked_when_idle():
    log = Log(A=[R, R, S])
    ex = make('<Sequence><A _skipIf="skip"/></Sequence>', log.factories(), blackboard={"skip": 0})
    assert ex.tick_once() == R
    ex.root_blackboard.set("skip", 1)
    assert ticks(ex, 2) == [R, S]  # not re-evaluated while RUNNING


# ---------------------------------------------------------------- ports

PAL = Palette("4", [
    NodeModel("Move", "Action", {
        "x": PortModel("x", "input", "double"),
        "n": PortModel("n", "input", "int", "3"),
        "ok": PortModel("ok", "input", "bool"),
        "label": PortModel("label", "input", "std::string"),
        "out": PortModel("out", "output", "int"),
    }),
])


class Move(Leaf):
    seen: list = []

    def on_start(self):
        Move.seen.append((self.ctx.get_input("x"), self.ctx.get_input("n"), self.ctx.get_input("ok", None),
                          self.ctx.get_input("label", "none")))
        if self.ctx.has_input("label"):
            self.ctx.set_output("out", 7)
        return Status.SUCCESS


def test_port_type_conversion_defaults_and_outputs():
    Move.seen = []
    ex = make('<Sequence><Move x="1.5" ok="true" label="{=}" out="{res}"/><Move x="2" n="{res}"/></Sequence>',
              {"Move": Move}, palette=PAL, blackboard={"label": "L"})
    assert ex.tick_once() == S
    assert Move.seen == [(1.5, 3, True, "L"), (2.0, 7, None, "none")]
    assert ex.root_blackboard["res"] == 7


def test_bad_port_value_and_missing_port():
    ex = make('<Move x="abc"/>', {"Move": Move}, palette=PAL)
    with pytest.raises(PortError, match=r"port \[x\].*double"):
        ex.tick_once()
    ex = make('<Move/>', {"Move": Move}, palette=PAL)
    with pytest.raises(PortError, match=r"Missing input port \[x\]"):
        ex.tick_once()
    ex = make('<Move x="{nowhere}"/>', {"Move": Move}, palette=PAL)
    with pytest.raises(PortError, match="not set"):
        ex.tick_once()


def test_unknown_port_node_and_missing_leaf_are_load_errors():
    with pytest.raises(ExecutorError, match=r"port with name \[y\]"):
        make('<Move x="1" y="2"/>', {"Move": Move}, palette=PAL)
    with pytest.raises(ExecutorError, match="Node not recognized: FlyTo"):
        make("<FlyTo/>")
    with pytest.raises(ExecutorError, match="no implementation"):
        make('<Move x="1"/>', palette=PAL)
    with pytest.raises(ExecutorError, match=r"line 1"):
        make("<Sequence><FlyTo/></Sequence>")


def test_blackboard_type_conflict_is_a_load_error():
    pal = Palette("4", [NodeModel("A", "Action", {"p": PortModel("p", "output", "int")}),
                        NodeModel("B", "Action", {"p": PortModel("p", "input", "bool")})])
    with pytest.raises(ExecutorError, match="created with type"):
        make('<Sequence><A p="{k}"/><B p="{k}"/></Sequence>', {"A": Leaf, "B": Leaf}, palette=pal)


# ---------------------------------------------------------------- SubTree

SUB = '<BehaviorTree ID="Sub"><Script code="out := inp * 2; _private := 1"/></BehaviorTree>'


def test_subtree_remapping_and_isolation():
    ex = make('<SubTree ID="Sub" inp="{a}" out="{b}"/>', extra=SUB, blackboard={"a": 4})
    assert ex.tick_once() == S
    bb = ex.root_blackboard
    assert bb["b"] == 8.0 and "_private" not in bb and "out" not in bb


def test_subtree_literal_remap_and_equal_shortcut():
    ex = make('<Sequence><SubTree ID="Sub" inp="21" out="{=}"/></Sequence>', extra=SUB)
    assert ex.tick_once() == S
    assert ex.root_blackboard["out"] == 42.0


def test_subtree_autoremap_shares_all_but_private_keys():
    ex = make('<SubTree ID="Sub" _autoremap="true"/>', extra=SUB, blackboard={"inp": 1})
    assert ex.tick_once() == S
    assert ex.root_blackboard["out"] == 2.0 and "_private" not in ex.root_blackboard


def test_subtree_without_remap_cannot_see_parent_but_root_at_syntax_can():
    with pytest.raises(ExecutorError, match="Variable not found: inp"):
        make('<SubTree ID="Sub"/>', extra=SUB, blackboard={"inp": 1}).tick_once()
    sub = '<BehaviorTree ID="G"><Script code="@total += 1"/></BehaviorTree>'
    ex = make('<Sequence><SubTree ID="G"/><SubTree ID="G"/></Sequence>', extra=sub, blackboard={"total": 0})
    assert ex.tick_once() == S and ex.root_blackboard["total"] == 2


def test_subtree_errors():
    with pytest.raises(ExecutorError, match="Can't find a tree with name: Nope"):
        make('<SubTree ID="Nope"/>')
    with pytest.raises(ExecutorError, match="recursive SubTree"):
        make('<SubTree ID="Loop"/>', extra='<BehaviorTree ID="Loop"><SubTree ID="Loop"/></BehaviorTree>')
    model = '<TreeNodesModel><SubTree ID="Sub"><input_port name="inp"/></SubTree></TreeNodesModel>'
    with pytest.raises(ExecutorError, match=r"mandatory port called \[inp\]"):
        make('<SubTree ID="Sub" out="{b}"/>', extra=SUB + model)


def test_subtree_paths_lines_and_tree_ids():
    ex = make('<Sequence><AlwaysSuccess/><SubTree ID="Sub" inp="1" out="{b}"/></Sequence>', extra=SUB)
    paths = [n.info.path for n in ex.nodes]
    assert paths == ["Main/Sequence[0]", "Main/Sequence[0]/AlwaysSuccess[0]", "Main/Sequence[0]/SubTree[1]",
                     "Main/Sequence[0]/SubTree[1]/Sub/Script[0]"]
    assert ex.nodes[-1].info.tree_id == "Sub"
    assert [n.info.uid for n in ex.nodes] == [1, 2, 3, 4]


def test_explicit_form_and_lines():
    text = ('<root BTCPP_format="4">\n<BehaviorTree ID="T">\n  <Control ID="Sequence">\n'
            '    <Action ID="AlwaysSuccess"/>\n  </Control>\n</BehaviorTree>\n</root>')
    ex = Executor(Document(text), {})
    assert ex.tick_once() == S
    assert [n.info.line for n in ex.nodes] == [3, 4]
    assert [n.info.type for n in ex.nodes] == ["Sequence", "AlwaysSuccess"]


def test_main_tree_selection_errors():
    two = '<root BTCPP_format="4"><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree><BehaviorTree ID="B"><AlwaysFailure/></BehaviorTree></root>'
    with pytest.raises(ExecutorError, match="main_tree_to_execute"):
        Executor(Document(two), {})
    assert Executor(Document(two), {}, tree_id="B").tick_once() == F
    with pytest.raises(ExecutorError, match="cannot be parsed"):
        Executor(Document("<root><BehaviorTree"), {})


# ---------------------------------------------------------------- trace, run loop

def test_trace_and_status_changes():
    log = Log(A=[R, S])
    clock = Clock()
    ex = make("<Sequence><A/><AlwaysSuccess _skipIf='1'/></Sequence>", log.factories(), clock=clock)
    r = ex.run(dt=0.5)
    assert r.status == S and r.ticks == 2 and r.time == 0.5
    ev = {e.path: e for e in ex.trace}
    a = ev["Main/Sequence[0]/A[0]"]
    assert (a.start, a.end, a.status, a.line) == (0.0, 0.5, S, 1)
    skipped = ev["Main/Sequence[0]/AlwaysSuccess[1]"]
    assert skipped.status == K and skipped.start == skipped.end == 0.5
    assert (0.0, 2, I, R) in ex.status_changes and (0.5, 2, R, S) in ex.status_changes


def test_halted_nodes_close_their_trace_event():
    log = Log(A=[R])
    ex = make("<Sequence><A/></Sequence>", log.factories())
    ex.tick_once()
    ex.halt()
    a = [e for e in ex.trace if e.type == "A"][0]
    assert a.halted and a.status == I and a.end == 0.0
    assert log.events[-1] == ("A", "halt")
    assert all(n.status == I for n in ex.nodes)


def test_run_steps_the_world_and_times_out():
    steps = []
    ex = make("<KeepRunningUntilFailure><AlwaysSuccess/></KeepRunningUntilFailure>")
    r = ex.run(step=steps.append, dt=0.25, max_time=2.0)
    assert r.timed_out and r.status == R and r.time == pytest.approx(2.0)
    assert len(steps) == 8 and all(s == 0.25 for s in steps)
    assert ex.root.status == I  # halted


def test_run_cancel_raises_cancelled_and_halts():
    log = Log(A=[R])
    ev = threading.Event()
    ex = make("<A/>", log.factories())
    with pytest.raises(Cancelled):
        ex.run(step=lambda dt: ev.set(), dt=0.1, cancel=ev)
    assert log.events == [("A", "start"), ("A", "halt")]


def test_run_honours_wake_up_without_advancing_time():
    ex = make("<SequenceWithMemory><AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/></SequenceWithMemory>")
    r = ex.run(dt=1.0)
    assert r.status == S and r.time == 0.0 and r.ticks == 3


def test_leaf_factories_accept_status_and_callables():
    ex = make("<Sequence><A/><B/></Sequence>", {"A": Status.SUCCESS, "B": lambda info, ctx: (lambda c: False)})
    assert ex.tick_once() == F
    ex = make("<A/>", {"A": scripted_leaf(["RUNNING", "FAILURE"])})
    assert ticks(ex, 2) == [R, F]
    with pytest.raises(ExecutorError, match="not a Leaf"):
        make("<A/>", {"A": lambda info, ctx: 42})
    with pytest.raises(ExecutorError, match="must never return RUNNING"):
        make("<A/>", {"A": function_leaf(lambda ctx: Status.RUNNING)}).tick_once()


# ---------------------------------------------------------------- details

def test_delay_zero_still_yields_once():
    ex = make('<Delay delay_msec="0"><AlwaysSuccess/></Delay>')
    assert ticks(ex, 2) == [R, S]
    r = make('<Delay delay_msec="0"><AlwaysSuccess/></Delay>').run(dt=1.0)
    assert r.status == S and r.time == 0.0  # the wake-up re-ticks at once


def test_scripting_enums_in_scripts_and_switch():
    ex = make('<Sequence><Script code="c := RED"/><ScriptCondition code="c == 2"/></Sequence>', enums={"RED": 2})
    assert ex.tick_once() == S
    log = Log(A=[S], B=[S], D=[S])
    make('<Switch2 variable="{v}" case_1="GREEN" case_2="RED"><A/><B/><D/></Switch2>', log.factories(),
         blackboard={"v": "2"}, enums={"RED": 2, "GREEN": 1}).tick_once()
    assert log.names() == ["B"]
    with pytest.raises(ExecutorError, match="Variable not found: RED"):
        make('<Script code="c := RED"/>').tick_once()


def test_all_skipped_control_closes_its_trace_event_as_skipped():
    ex = make('<Sequence><AlwaysSuccess _skipIf="1"/></Sequence>')
    assert ex.tick_once() == K
    seq = [e for e in ex.trace if e.type == "Sequence"]
    assert len(seq) == 1 and seq[0].status == K and seq[0].end == 0.0


def test_loop_copies_a_vector_but_consumes_a_shared_queue():
    vec = [1, 2]
    ex = make('<LoopInt queue="{q}" value="{n}"><AlwaysSuccess/></LoopInt>', blackboard={"q": vec})
    assert ticks(ex, 3) == [R, R, S]
    assert vec == [1, 2] and ex.root_blackboard["n"] == 2


def test_precondition_script_errors_at_load():
    with pytest.raises(ExecutorError, match="if:"):
        make('<Precondition if="x ==" else="FAILURE"><AlwaysSuccess/></Precondition>')
    with pytest.raises(ExecutorError, match="code:"):
        make('<Script code="a := (1"/>')


def test_halt_tree_runs_every_on_halted_script():
    ex = make('<Sequence><AlwaysSuccess _onHalted="n += 1"/><AlwaysSuccess _onHalted="n += 1"/></Sequence>',
              blackboard={"n": 0})
    ex.tick_once()
    ex.halt()  # BT.CPP's haltTree visits every node with haltNode()
    assert ex.root_blackboard["n"] == 2


def test_try_catch_all_skipped_and_catch_child_skipped_try():
    assert make('<TryCatch><AlwaysFailure _skipIf="1"/><AlwaysSuccess/></TryCatch>').tick_once() == K
    with pytest.raises(ExecutorError, match="at least 2"):
        make("<TryCatch><AlwaysSuccess/></TryCatch>").tick_once()


def test_blackboard_api_for_leaves():
    class Writer(Leaf):
        def on_start(self):
            bb = self.ctx.blackboard
            bb["seen"] = bb.get("start", 0) + 1
            return Status.SUCCESS

    ex = make("<W/>", {"W": Writer}, blackboard={"start": 41})
    assert ex.tick_once() == S
    assert ex.root_blackboard.to_dict() == {"start": 41, "seen": 42}
    ex.root_blackboard.set("start", "7")  # an int entry converts strings like BT.CPP
    assert ex.root_blackboard["start"] == 7
    with pytest.raises(PortError, match="int"):
        ex.root_blackboard.set("start", "seven")


def test_an_exception_in_a_leaf_names_the_node():
    class Broken(Leaf):
        def on_start(self):
            raise ZeroDivisionError("boom")

    ex = make("<Sequence>\n<Broken/></Sequence>", {"Broken": Broken})
    with pytest.raises(ExecutorError, match=r"Broken.*line 2.*ZeroDivisionError: boom") as e:
        ex.tick_once()
    assert e.value.line == 2 and e.value.path == "Main/Sequence[0]/Broken[0]"


def test_root_blackboard_pointer_in_ports_inside_a_subtree():
    Move.seen = []
    sub = '<BehaviorTree ID="Go"><Move x="{@gx}" out="{@result}"/></BehaviorTree>'
    ex = make('<SubTree ID="Go"/>', {"Move": Move}, extra=sub, palette=PAL, blackboard={"gx": 2.5})
    assert ex.tick_once() == S
    assert Move.seen == [(2.5, 3, None, "none")]
    assert "result" not in ex.root_blackboard  # no label: Move wrote nothing


def test_from_text_convenience():
    ex = Executor.from_text(tree("<AlwaysFailure/>"))
    assert ex.tick_once() == F


def test_single_tree_without_id_and_no_tree():
    ex = Executor(Document('<root BTCPP_format="4"><BehaviorTree><AlwaysSuccess/></BehaviorTree></root>'), {})
    assert ex.tick_once() == S and ex.nodes[0].info.path == "BehaviorTree/AlwaysSuccess[0]"
    with pytest.raises(ExecutorError, match="no <BehaviorTree>"):
        Executor(Document('<root BTCPP_format="4"><TreeNodesModel/></root>'), {})
    with pytest.raises(ExecutorError, match="Can't find a tree with name: X"):
        Executor(Document(tree("<AlwaysSuccess/>")), {}, tree_id="X")


@pytest.mark.parametrize(
    "text,type_name,expected",
    [
        ("42", "int", 42), ("-3", "int32_t", -3), ("7", "unsigned", 7), ("2.5", "double", 2.5),
        ("1e3", "float", 1000.0), ("true", "bool", True), ("0", "bool", False), ("FALSE", "bool", False),
        ("SUCCESS", "NodeStatus", Status.SUCCESS), ("SKIPPED", "BT::NodeStatus", Status.SKIPPED),
        ("hello", "std::string", "hello"), ("1;2;3", "std::vector<int>", [1, 2, 3]),
        ("a;b", "std::shared_ptr<std::deque<std::string>>", ["a", "b"]),
        ("1.5,2", "my_app::Pose2D", "1.5,2"),  # a user type: the leaf parses it
        ("1.5;2;0", "geometry_msgs::msg::Point", "1.5;2;0"),  # Nav2's: checked (x;y;z), then the leaf parses it
        ("x", None, "x"),
    ],
)
def test_convert_from_string(text, type_name, expected):
    from treewright.sim.executor import convert_from_string

    got = convert_from_string(text, type_name)
    assert (list(got) if not isinstance(expected, (str, int, float, Status)) else got) == expected


@pytest.mark.parametrize("text,type_name", [("+3", "int"), ("-1", "unsigned"), ("yes", "bool"),
                                            ("abc", "double"), ("DONE", "NodeStatus"), ("1;x", "std::vector<int>")])
def test_convert_from_string_rejects(text, type_name):
    from treewright.sim.executor import convert_from_string

    with pytest.raises(ValueError, match="convert"):
        convert_from_string(text, type_name)


def test_clear_records_and_record_off():
    ex = make("<Sequence><AlwaysSuccess/><AlwaysSuccess/></Sequence>")
    ex.tick_once()
    assert len(ex.trace) == 3 and len(ex.status_changes) == 7
    ex.clear_records()
    assert ex.trace == [] and ex.status_changes == []
    ex.tick_once()
    assert [e.type for e in ex.trace] == ["Sequence", "AlwaysSuccess", "AlwaysSuccess"]
    quiet = make("<Sequence><AlwaysSuccess/></Sequence>", record=False)
    assert quiet.tick_once() == S and quiet.trace == [] and quiet.status_changes == []


def test_timeout_timer_halts_the_child_between_ticks_at_the_deadline():
    log = Log(A=[R])
    clock = Clock()
    ex = make('<Timeout msec="250"><A/></Timeout>', log.factories(), clock=clock)
    out = []
    for _ in range(4):
        out.append(ex.tick_once())
        clock.advance(0.1)
    assert out == [R, R, R, F]
    a = [e for e in ex.trace if e.type == "A"][0]
    assert a.halted and a.end == pytest.approx(0.25)  # halted by the timer, not at the next tick
    assert log.events == [("A", "start"), ("A", "run"), ("A", "run"), ("A", "halt")]


def test_clock_timers_run_in_order_and_can_be_cancelled():
    clock = Clock()
    seen = []
    clock.call_at(0.3, lambda: seen.append(("b", clock.now)))
    h = clock.call_at(0.2, lambda: seen.append(("x", clock.now)))
    clock.call_at(0.1, lambda: seen.append(("a", clock.now)))
    clock.cancel(h)
    clock.advance(0.25)
    assert seen == [("a", 0.1)] and clock.now == 0.25
    clock.advance(0.25)
    assert seen == [("a", 0.1), ("b", 0.3)] and clock.now == 0.5
    with pytest.raises(ValueError):
        clock.advance(-1)


def test_endless_wake_ups_are_bounded_per_step():
    ex = make('<Repeat num_cycles="-1"><AlwaysSuccess/></Repeat>')
    r = ex.run(dt=1.0, max_time=3.0)
    assert r.timed_out and r.ticks == 4 * (1 + ex.max_wakeups)


def test_a_tree_too_deep_for_python_is_refused_with_a_clear_error():
    """3,000 SubTrees each calling the next: Python's recursion limit, not a crash (the validator checks
    such a chain; test/core/test_never_crash.py)."""
    from treewright.bt.document import Document
    from treewright.sim.executor import Executor, ExecutorError

    def chain(n):
        calls = "".join(f'<BehaviorTree ID="T{k}"><SubTree ID="T{k + 1}"/></BehaviorTree>' for k in range(n))
        return f'<root BTCPP_format="4" main_tree_to_execute="T0">{calls}<BehaviorTree ID="T{n}"><AlwaysSuccess/></BehaviorTree></root>'

    assert Executor(Document(chain(50))).tick_once().name == "SUCCESS"
    with pytest.raises(ExecutorError, match="nests too deep"):
        Executor(Document(chain(3000)))
