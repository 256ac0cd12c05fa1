"""Simulation is bounded: tree size (checked at load, and by check as BT304), the strings scripts build,
the wall time of construction and of every tick, and the records a long run keeps."""
from __future__ import annotations

import time

import pytest

from treewright.bt.document import Document
from treewright.check import check_text
from treewright.check.size import Sizes
from treewright.sim.executor import Executor, ExecutorError, WallTimeExceeded


def chain(depth: int, calls: int = 2, main: bool = True) -> str:
    """depth trees, each calling the next `calls` times: calls**depth leaves from a few KB of XML."""
    trees = [f'<BehaviorTree ID="T{i}"><Sequence>' + f'<SubTree ID="T{i + 1}"/>' * calls + "</Sequence></BehaviorTree>"
             for i in range(depth)]
    trees.append(f'<BehaviorTree ID="T{depth}"><AlwaysSuccess/></BehaviorTree>')
    attrs = ' main_tree_to_execute="T0"' if main else ""
    return f'<root BTCPP_format="4"{attrs}>\n' + "\n".join(trees) + "\n</root>\n"


def reactive(n: int) -> str:
    """A ReactiveSequence that re-ticks n children on every tick and never ends."""
    kids = "".join("<AlwaysSuccess/>" for _ in range(n))
    return ('<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><ReactiveSequence>'
            f'{kids}<Sleep msec="100000000"/></ReactiveSequence></BehaviorTree></root>')


def test_check_reports_a_tree_that_expands_past_the_limit():
    text = chain(30)
    assert len(text) < 4000
    t0 = time.perf_counter()
    _doc, diags = check_text(text)
    assert time.perf_counter() - t0 < 5
    (d,) = [d for d in diags if d.code == "BT304"]
    assert d.severity.label == "error"
    assert "more than 100,000 nodes" in d.message and "T0 calls T1 2 times" in d.message
    assert text[d.span.start:d.span.end] == "T0"


def test_without_a_main_tree_the_outermost_big_trees_are_reported():
    _doc, diags = check_text(chain(30, main=False))
    assert [d.message.split()[1] for d in diags if d.code == "BT304"] == ["T0"]


def test_small_trees_have_no_finding_and_the_count_is_what_the_executor_builds():
    for text in (chain(8), chain(4, calls=3), reactive(50)):
        doc, diags = check_text(text)
        assert not [d for d in diags if d.code == "BT304"]
        ex = Executor(Document(text), {})
        assert Sizes(doc.trees).of(doc.main_tree_id) == len(ex.nodes)


def test_the_executor_refuses_the_tree_before_building_it():
    t0 = time.perf_counter()
    with pytest.raises(ExecutorError, match="BT304.*more than 100,000 nodes"):
        Executor(Document(chain(30)), {})
    assert time.perf_counter() - t0 < 5
    with pytest.raises(ExecutorError, match="more than 1,000 nodes"):
        Executor(Document(chain(12)), {}, max_nodes=1000)


def test_construction_counts_against_the_deadline():
    doc = Document(reactive(3000))
    with pytest.raises(WallTimeExceeded) as e:
        Executor(doc, {}, deadline=time.perf_counter() - 1)
    assert e.value.phase == "build"


def test_a_long_tick_loop_stops_at_the_deadline():
    ex = Executor(Document(reactive(2000)), {})
    t0 = time.perf_counter()
    with pytest.raises(WallTimeExceeded) as e:
        ex.run(dt=0.1, max_time=1e9, deadline=time.perf_counter() + 0.5)
    assert e.value.phase == "run"
    assert time.perf_counter() - t0 < 3
    assert ex.ticks > 0 and ex.root.status.value == "IDLE"  # halted


def test_records_of_a_long_run_keep_their_first_and_last_parts():
    full = Executor(Document(reactive(300)), {})
    capped = Executor(Document(reactive(300)), {}, max_records=400)
    for ex in (full, capped):
        ex.run(dt=0.1, max_time=30.0)  # 300 ticks of 600 status changes each
    assert len(full.trace) > 50_000
    assert len(capped.trace) + capped.trace_omitted == len(full.trace)
    assert len(capped.trace) < 70_000 + 400 and capped.trace_omitted > 0
    key = lambda e: (e.uid, e.start, e.end, e.status)  # noqa: E731
    assert [key(e) for e in capped.trace[:300]] == [key(e) for e in full.trace[:300]]
    assert [key(e) for e in capped.trace[-100:]] == [key(e) for e in full.trace[-100:]]
    assert len(capped.status_changes) + capped.changes_omitted == len(full.status_changes)


@pytest.mark.parametrize("code", ["s := s + s", "s := s .. s", "s += s"])
def test_a_script_that_doubles_a_string_stops_with_a_clear_error(code):
    text = ('<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><Sequence>'
            "<Script code=\"s := 'ab'\"/>"
            f'<Repeat num_cycles="-1"><Script code="{code}"/></Repeat></Sequence></BehaviorTree></root>')
    ex = Executor(Document(text), {})
    with pytest.raises(ExecutorError, match="caps strings a script builds at 1,048,576 characters"):
        ex.run(dt=0.1, max_time=100.0)
    assert len(ex.root_blackboard.get("s")) <= 1 << 20


def test_run_seed_counts_every_phase_against_the_wall_limit():
    from treewright.sim.api import run_seed, validate
    from treewright.sim.tasks import load_task

    task = load_task("t1-navigation")
    doc, errors = validate(reactive(2000), task)
    assert not errors
    t0 = time.perf_counter()
    r = run_seed(doc, task, 1, wall_limit_s=0.01)
    assert time.perf_counter() - t0 < 10
    assert not r.passed and r.reason.startswith("stopped after 0.01 s of wall time")
    assert r.timed_out


def test_simulate_refuses_an_exponential_tree_as_invalid():
    from treewright.sim.api import simulate

    t0 = time.perf_counter()
    rep = simulate(chain(30).replace("<AlwaysSuccess/>", '<MoveTo x="0" y="0"/>'), "t1-navigation", seeds=[1])
    assert time.perf_counter() - t0 < 10
    assert rep.invalid and [d["code"] for d in rep.diagnostics] == ["BT304"]


def test_a_single_tree_without_id_calling_included_trees_is_measured_too():
    """A file's one tree without ID, whose SubTrees come from an included file (simulate attaches
    those trees to the document before it builds the executor)."""
    included = Document(chain(30))
    doc = Document('<root BTCPP_format="4"><BehaviorTree><Sequence><SubTree ID="T0"/></Sequence>'
                   "</BehaviorTree></root>")
    doc.trees.update(included.trees)
    t0 = time.perf_counter()
    with pytest.raises(ExecutorError, match="BT304: Tree \\(the tree without ID\\) .*\\(it calls T0 1 time, T0 calls T1"):
        Executor(doc, {})
    assert time.perf_counter() - t0 < 5
