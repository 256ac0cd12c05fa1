"""The nine tasks: their files, their reference solutions under every seed, and wrong trees failing
for the right reason. Simulations are shared through module-level caches to keep the run short."""
from __future__ import annotations

import json
import threading
from functools import lru_cache
from pathlib import Path

import pytest

from treewright import MODELS, ROOT
from treewright.bt.palette import Palette
from treewright.cancel import Cancelled
from treewright.check import check_text
from treewright.check.diagnostic import Severity
from treewright.sim.api import SimulationError, simulate
from treewright.sim.tasks import all_tasks, load_task
from treewright.taskdir import task_ids

PROMPTS = MODELS / "data" / "btgenbot" / "derived" / "eval_task_prompts.json"
IDS = ["t1-navigation", "t2-priority-navigation", "t3-fallback-navigation", "t4-navigation-arm", "t5-exploration",
       "t6-manipulator-exploration", "t7-active-vision-picking", "t8-material-processing",
       "t9-multi-station-assembly"]


def tree(body: str) -> str:
    return f'<root BTCPP_format="4" main_tree_to_execute="Main">\n<BehaviorTree ID="Main">\n{body}\n</BehaviorTree>\n</root>\n'


def moves(*pts, node="MoveTo") -> str:
    return "".join(f'<{node} x="{x}" y="{y}"/>' for x, y in pts)


@lru_cache(maxsize=None)
def run(task_id: str, text: str, seeds: tuple[int, ...] | None = None, budget: float | None = None):
    return simulate(text, task_id, seeds=list(seeds) if seeds else None, time_budget_s=budget)


def reference(task_id: str) -> str:
    return (ROOT / "tasks" / task_id / "reference.xml").read_text()


# ---- task files -----------------------------------------------------------------------------

def test_the_nine_tasks_exist():
    assert task_ids() == sorted(IDS)


@pytest.mark.parametrize("task_id", IDS)
def test_task_files(task_id):
    t = load_task(task_id)
    spec = t.spec
    for key in ("id", "name", "zero_shot_task", "one_shot_task", "one_shot_example_description", "seeds",
                "time_budget_s", "world", "rule"):
        assert key in spec, key
    assert spec["id"] == task_id
    assert len(set(t.seeds)) >= 5
    if PROMPTS.is_file():  # the texts are the paper's, verbatim
        paper = {p["task"]: p for p in json.loads(PROMPTS.read_text())["tasks"]}[spec["paper_task"]]
        for key in ("zero_shot_task", "one_shot_task", "one_shot_example_description"):
            assert spec[key] == paper[key]
    palette = Palette.from_files([t.palette_path])
    names = {m.name for m in palette.user.values()}
    assert names and all(n[0].isupper() for n in names)  # PascalCase even where the paper writes moveTo
    for f in ("example.xml", "reference.xml"):
        _, diags = check_text((t.dir / f).read_text(), palette)
        assert [d.message for d in diags if d.severity == Severity.ERROR] == [], f
    # every palette node has a skill in the world
    world = t.make_world(t.seeds[0])
    try:
        assert names <= set(world.leaves())
    finally:
        world.close()


# ---- reference solutions --------------------------------------------------------------------

@pytest.mark.parametrize("task_id", IDS)
def test_reference_passes_under_every_seed(task_id):
    rep = run(task_id, reference(task_id))
    assert [s.seed for s in rep.seeds] == load_task(task_id).seeds
    assert rep.passed, "\n".join(rep.summary_lines())
    for s in rep.seeds:
        assert not s.timed_out and s.sim_time > 0.5
        assert s.trace and all(ev["line"] >= 1 for ev in s.trace)


def test_seed_sets_include_no_failure_and_failures_at_different_steps():
    t3 = run("t3-fallback-navigation", reference("t3-fallback-navigation"))
    blocked = [s.final_state["blocked_location"] for s in t3.seeds]
    assert None in blocked and len({tuple(b) for b in blocked if b}) >= 3
    t9 = run("t9-multi-station-assembly", reference("t9-multi-station-assembly"))
    injected = [s.scenario["fail"] for s in t9.seeds]
    assert None in injected
    assert len({f["action"] for f in injected if f}) >= 3
    assert any("delivered it to Parking" in s.reason for s in t9.seeds)
    assert sum("recovered from the injected failure" in s.reason for s in t9.seeds) == len(t9.seeds) - 1


# ---- wrong trees fail for the right reason --------------------------------------------------

def one(task_id, body, seed=1, budget=None):
    rep = run(task_id, tree(body), (seed,), budget)
    assert not rep.invalid, rep.diagnostics
    return rep.seeds[0]


def test_t1_wrong_order_missing_location_and_never_ending():
    s = one("t1-navigation", f"<Sequence>{moves((0, 0), (4, 7), (2, 3), (5, 11))}</Sequence>")
    assert not s.passed and "wrong order: visited (4, 7) before (2, 3)" in s.reason
    # the verdict names the leaves: (2, 3)'s MoveTo must act before (4, 7)'s, which acted first
    assert s.order == {"first": "Main/Sequence[0]/MoveTo[2]", "then": "Main/Sequence[0]/MoveTo[1]"}
    assert s.to_dict()["order"] == s.order
    assert all(e["by"].startswith("Main/Sequence[0]/MoveTo[") for e in s.events if e["kind"] in ("move_start", "arrived"))
    s = one("t1-navigation", f"<Sequence>{moves((0, 0), (2, 3), (4, 7))}</Sequence>")
    assert not s.passed and s.reason.startswith("never reached (5, 11)")
    s = one("t1-navigation", f'<Repeat num_cycles="-1"><Sequence>{moves((0, 0), (2, 3))}</Sequence></Repeat>',
            budget=20)
    assert not s.passed and s.timed_out and s.status == "RUNNING"
    assert "did not finish within the time budget of 20 s" in s.reason
    s = one("t1-navigation", f"<Sequence>{moves((0, 0), (2, 3), (2, 3), (4, 7), (5, 11))}</Sequence>")
    assert not s.passed and "more than once" in s.reason


def test_t2_priority_order():
    s = one("t2-priority-navigation", f"<Sequence>{moves((0, 0), (2, 3), (4, 7), (5, 11))}</Sequence>")
    assert not s.passed and "(0, 0) (reading 10) visited before (2, 3) (reading 20 > 15)" in s.reason
    s = one("t2-priority-navigation", f"<Sequence>{moves((5, 11), (2, 3), (4, 7), (0, 0))}</Sequence>")
    assert s.passed, s.reason  # any order inside each group


def test_t3_without_fallback_fails_where_a_location_is_blocked():
    plain = f"<Sequence>{moves((0, 0), (2, 3), (4, 7), (5, 11))}</Sequence>"
    assert one("t3-fallback-navigation", plain, seed=1).passed  # nothing blocked under seed 1
    s = one("t3-fallback-navigation", plain, seed=3)  # (4, 7) becomes unreachable on the way
    assert not s.passed and "(4, 7) became unreachable" in s.reason and "instead of skipping it" in s.reason
    assert any(f["node"] == "MoveTo" for f in s.failed_nodes)
    # skipping a reachable location is not allowed
    s = one("t3-fallback-navigation", f"<Sequence>{moves((0, 0), (4, 7), (5, 11))}</Sequence>", seed=1)
    assert not s.passed and "never reached (2, 3)" in s.reason


def test_t4_arm_at_every_location():
    body = "<Sequence>" + "".join(f'<MoveTo x="{x}" y="{y}"/><ActivateManipulator/>' for x, y in
                                  [(0, 0), (2, 3), (4, 7)]) + '<MoveTo x="5" y="11"/></Sequence>'
    s = one("t4-navigation-arm", body)
    assert not s.passed and "the arm was not activated at (5, 11)" in s.reason
    s = one("t4-navigation-arm", f"<Sequence><ActivateManipulator/>{moves((0, 0), (2, 3), (4, 7), (5, 11))}</Sequence>")
    assert not s.passed and "not at a task location" in s.reason


def test_t5_exploration_must_complete():
    s = one("t5-exploration", "<Sequence><GenerateNextDestination/><MoveToDestination/></Sequence>")
    assert not s.passed and s.reason.startswith("exploration incomplete")
    s = one("t5-exploration", '<Repeat num_cycles="-1"><Sequence><GenerateNextDestination/><MoveToDestination/>'
                              '</Sequence></Repeat>')
    assert not s.passed and s.final_state["coverage"] >= 0.9 and "ended with FAILURE" in s.reason


def test_t6_needs_retry_and_approach():
    no_retry = "<Sequence><MoveToNewConfiguration/><CheckForTarget/><ApproachTarget/></Sequence>"
    assert one("t6-manipulator-exploration", no_retry, seed=1).passed  # target in the first view
    s = one("t6-manipulator-exploration", no_retry, seed=4)
    assert not s.passed and "the target was never seen" in s.reason
    s = one("t6-manipulator-exploration", (ROOT / "tasks/t6-manipulator-exploration/example.xml").read_text()
            .split("<BehaviorTree ID=\"MainTree\">")[1].split("</BehaviorTree>")[0])
    assert not s.passed and "did not approach the target" in s.reason


def test_t7_observation_limit_and_rest_on_failure():
    s = one("t7-active-vision-picking", "<Sequence><PerformObservation/><EstimateGrasp/><Pick/><MoveToDropPosition/>"
                                        "<Drop/><MoveToRestPosition/></Sequence>", seed=2)
    assert not s.passed and "stopped observing after 1 observations" in s.reason
    no_rest = ('<Sequence><RetryUntilSuccessful num_attempts="5"><Sequence><PerformObservation/><EstimateGrasp/>'
               "</Sequence></RetryUntilSuccessful><Pick/><MoveToDropPosition/><Drop/><MoveToRestPosition/></Sequence>")
    s = one("t7-active-vision-picking", no_rest, seed=5)
    assert not s.passed and "did not return to rest" in s.reason
    three = no_rest.replace('num_attempts="5"', 'num_attempts="3"')
    s = one("t7-active-vision-picking", three, seed=5)
    assert not s.passed and "gave up after 3 observations" in s.reason


def test_t8_button_order_and_evaluation():
    s = one("t8-material-processing", '<Sequence><PressButton label="Button R"/><PressButton label="Button P"/>'
                                      '<PressButton label="Button C"/></Sequence>', seed=2)
    assert not s.passed and "before it was complete" in s.reason
    s = one("t8-material-processing", '<Sequence><PressButton label="Button R"/><PressButton label="Button P"/>'
                                      '<EvaluateProcessing/><PressButton label="Button C"/></Sequence>', seed=2)
    assert not s.passed and "never pressed 'Button C'" in s.reason
    s = one("t8-material-processing", '<Sequence><PressButton label="Button R"/><PressButton label="Button A"/>'
                                      '</Sequence>', seed=1)
    assert not s.passed and "'Button A', which is not part of the job" in s.reason
    s = one("t8-material-processing", '<Sequence><PressButton label="Button R"/><PressButton label="Button C"/>'
                                      '<PressButton label="Button P"/></Sequence>', seed=1)
    assert not s.passed and s.reason == "wrong order: pressed Button R -> Button C -> Button P"
    assert s.order == {"first": "Main/Sequence[0]/PressButton[2]", "then": "Main/Sequence[0]/PressButton[1]"}
    # the job done, then a second wait loop that never ends: the verdict names the leaf that acted only after
    done = ('<PressButton label="Button R"/><PressButton label="Button P"/><RetryUntilSuccessful num_attempts="-1">'
            '<EvaluateProcessing/></RetryUntilSuccessful><PressButton label="Button C"/>')
    s = one("t8-material-processing", f'<Sequence>{done}<RetryUntilSuccessful num_attempts="-1"><EvaluateProcessing/>'
                                      '</RetryUntilSuccessful></Sequence>', seed=1, budget=60)
    assert not s.passed and "buttons pressed correctly but the tree ended with RUNNING" in s.reason
    assert s.surplus["after"] == ["Main/Sequence[0]/RetryUntilSuccessful[4]/EvaluateProcessing[0]"]
    assert s.surplus["needed"] == ["Main/Sequence[0]/PressButton[0]", "Main/Sequence[0]/PressButton[1]",
                                   "Main/Sequence[0]/RetryUntilSuccessful[2]/EvaluateProcessing[0]",
                                   "Main/Sequence[0]/PressButton[3]"]
    assert s.order is None and s.to_dict()["surplus"] == s.surplus
    assert one("t8-material-processing", f"<Sequence>{done}</Sequence>", seed=1).passed
    s = one("t8-material-processing", '<Sequence><PressButton label="Button X"/></Sequence>', seed=1)
    assert not s.passed and any("no button labelled 'Button X'" in f["reason"] for f in s.failed_nodes)


def _t9_job() -> str:
    ref = reference("t9-multi-station-assembly")
    body = ref.split('<Sequence name="Assemble">')[1].split("</Sequence>")[0]
    return "".join(line.strip() for line in body.splitlines())


def test_t9_needs_recovery_and_never_counts_own_faults():
    job = _t9_job()
    s = one("t9-multi-station-assembly", f"<Sequence>{job}</Sequence>", seed=2)  # no recovery branch
    assert not s.passed and "the robot ended at Station A, not at Parking" in s.reason
    # a step skipped (Component B never fetched): the tree's own failure, not a recovery
    skipped = job.replace('<MoveTo location="Station B"/>', "").replace(
        '<Pick from="station" item="Component B"/>', "", 1)
    body = (f'<Fallback><Sequence>{skipped}</Sequence><Sequence><MoveTo location="Parking"/><EmptyTray/>'
            "</Sequence></Fallback>")
    s = one("t9-multi-station-assembly", body, seed=1)
    assert not s.passed and s.reason.startswith("the tree's own fault")
    assert s.final_state["robot"]["at"] == "Parking"  # it did go back: still not a recovery
    # B fetched before A: the world allows it, the description's order does not
    a = ('<MoveTo location="Station A"/><Pick from="station" item="Component A"/><Drop to="tray"/>')
    b = ('<MoveTo location="Station B"/><Pick from="station" item="Component B"/><Drop to="tray"/>')
    assert a in job and b in job
    swapped = job.replace(a, "@@").replace(b, a).replace("@@", b)
    s = one("t9-multi-station-assembly", f"<Sequence>{swapped}</Sequence>", seed=1)
    assert not s.passed and s.reason == ("wrong order: picked Component B at Station B before the robot put "
                                         "Component A on the tray")
    # the Drop that put A on the tray (the 6th step now) must act before the Pick of B (the 2nd)
    assert s.order == {"first": "Main/Sequence[0]/Drop[5]", "then": "Main/Sequence[0]/Pick[1]"}
    assert s.passed is False and one("t9-multi-station-assembly", f"<Sequence>{job}</Sequence>", seed=1).order is None


def test_bad_input_fails_the_node_with_a_clear_reason():
    s = one("t1-navigation", '<Sequence><MoveTo x="{gx}" y="3"/></Sequence>')  # an entry nobody wrote
    assert not s.passed and s.error is None
    assert s.failed_nodes[0]["line"] == 3 and s.failed_nodes[0]["reason"].startswith("port x:")
    s = one("t9-multi-station-assembly", '<Sequence><MoveTo location="Station Q"/></Sequence>')
    assert not s.passed and "unknown location 'Station Q'" in s.reason and s.error is None
    # names as trees write them: the paper's one-shot example says "Park"; case does not matter
    ref = reference("t9-multi-station-assembly").replace('"Parking"', '"Park"').replace('"Component B"', '"component b"')
    assert run("t9-multi-station-assembly", ref, (1,)).passed


def test_simulation_is_deterministic_per_seed():
    a = simulate(reference("t1-navigation"), "t1-navigation", seeds=[2])
    b = run("t1-navigation", reference("t1-navigation"))
    sb = next(s for s in b.seeds if s.seed == 2)
    assert a.seeds[0].path == sb.path and a.seeds[0].sim_time == sb.sim_time


def test_a_tree_that_spins_within_a_tick_is_stopped_by_the_wall_clock_limit():
    spin = tree('<Repeat num_cycles="-1"><Continue/></Repeat>')  # BT.CPP would loop forever in one tick
    rep = simulate(spin, "t3-fallback-navigation", seeds=[1], wall_limit_s=1.0)
    s = rep.seeds[0]
    assert not s.passed and s.timed_out and s.wall_time < 5
    assert s.reason.startswith("stopped after 1 s of wall time")
    assert len(s.trace) <= 4000 and (s.trace_omitted > 0 or len(s.trace) < 4000)  # reports stay small


def test_invalid_tree_is_not_simulated():
    rep = simulate(tree('<Sequence><FlyTo x="1"/></Sequence>'), "t1-navigation")
    assert rep.invalid and not rep.passed and not rep.seeds
    assert any("FlyTo" in d["message"] for d in rep.diagnostics) and rep.diagnostics[0]["line"] == 3


def test_unknown_task_and_cancel():
    with pytest.raises(SimulationError, match="unknown task"):
        simulate(reference("t1-navigation"), "t0-nothing")
    cancel = threading.Event()
    seen = []

    def progress(msg, frac):
        seen.append(msg)
        cancel.set()  # cancel as soon as the first seed starts

    with pytest.raises(Cancelled):
        simulate(reference("t1-navigation"), "t1-navigation", progress=progress, cancel=cancel)
    assert seen and "seed 1" in seen[0]


def test_all_tasks_load():
    assert [t.id for t in all_tasks()] == sorted(IDS)
    assert Path(load_task("t1-navigation").palette_path).is_file()


def test_a_new_task_of_a_known_kind_works_with_its_own_parameters(tmp_path):
    """Worlds and rules read their parameters from task.json: other locations, another yard."""
    import copy

    from treewright.bt.document import Document
    from treewright.sim.api import run_seed
    from treewright.sim.tasks import Task

    base = load_task("t1-navigation")
    spec = copy.deepcopy(base.spec)
    spec.update(id="x-navigation", seeds=[7])
    spec["world"].update(bounds=[-2.0, -2.0, 10.0, 6.0], start=[0.0, 0.0, 0.0])
    spec["rule"]["locations"] = [[8, 1], [3, 4], [6, 5]]
    task = Task("x-navigation", tmp_path, spec)
    palette = Palette.from_files([base.palette_path])
    good = Document(tree(f"<Sequence>{moves((8, 1), (3, 4), (6, 5))}</Sequence>"), palette)
    s = run_seed(good, task, 7)
    assert s.passed, s.reason
    assert s.reason == "visited (8, 1) -> (3, 4) -> (6, 5)"
    bad = Document(tree(f"<Sequence>{moves((8, 1), (6, 5), (3, 4))}</Sequence>"), palette)
    s = run_seed(bad, task, 7)
    assert not s.passed and "wrong order: visited (6, 5) before (3, 4)" in s.reason


def test_an_assembly_task_with_another_job(tmp_path):
    """The assembly world and rule follow task.json's job: here one component, other stations."""
    import copy

    from treewright.bt.document import Document
    from treewright.sim.api import run_seed
    from treewright.sim.tasks import Task

    base = load_task("t9-multi-station-assembly")
    spec = copy.deepcopy(base.spec)
    spec["world"].update(components={"Gear": "Station B"}, assembly_station="Station A", process_station="Station C",
                         product="Gearbox", home="Parking", scenarios={"1": {"fail": None}})
    spec.update(id="x-assembly", seeds=[1])
    task = Task("x-assembly", tmp_path, spec)
    palette = Palette.from_files([base.palette_path])
    job = ('<MoveTo location="Station B"/><Pick from="station" item="Gear"/><Drop to="tray"/>'
           '<MoveTo location="Station A"/><Pick from="tray" item="Gear"/><Drop to="station"/>'
           '<MoveTo location="Station C"/><ActivateProcess/><MoveTo location="Station A"/>'
           '<Pick from="station" item="Gearbox"/><Drop to="tray"/><MoveTo location="Parking"/>')
    s = run_seed(Document(tree(f"<Sequence>{job}</Sequence>"), palette), task, 1)
    assert s.passed, s.reason
    assert s.final_state["items"] == {"Gearbox": "tray"}
    s = run_seed(Document(tree(f"<Sequence>{job.replace('<ActivateProcess/>', '')}</Sequence>"), palette), task, 1)
    assert not s.passed and "Pick 'Gearbox' from Station A: it is not there (it is not made yet)" in s.reason
