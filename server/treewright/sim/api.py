"""treewright.sim.api.simulate: validate a tree against a task's palette, then run it in the task's
PyBullet world under each seed and judge the whole job. The CLI (`treewright simulate`) and the
language server ("Treewright: Simulate tree") both call this."""
from __future__ import annotations

import threading
import time
from pathlib import Path
from typing import Callable

from ..bt.files import read_regular
from ..bt.palette import Palette, PaletteError
from ..bt.palette import resolve as resolve_palette
from ..bt.parse import parse_xml
from ..bt.source import decode
from ..cancel import Cancelled
from ..check import check_source, check_text
from ..check.diagnostic import Severity
from ..taskdir import task_from_text  # noqa: F401  (the task comment; re-exported for callers of sim.api)
from .engine.clock import Clock
from .engine.errors import ExecutorError, WallTimeExceeded
from .engine.executor import Executor
from .report import SeedResult, SimulationReport, plot_path, write_report
from .rules import Outcome, judge
from .tasks import Task, TaskError, load_task

#: simulated seconds between two ticks of the tree (physics runs at 60 Hz in between)
TICK_DT = 0.1



#: wall-clock seconds a whole seed set may take (a tree that spins without letting simulated time
#: pass, or the slowest legitimate tree on a loaded machine); each seed gets its share
WALL_LIMIT_S = 100.0

Progress = Callable[[str, "float | None"], None]


class _WallLimit(Exception):
    pass


class SimulationError(Exception):
    """The simulation could not be set up (unknown task, unreadable palette)."""


def task_palette(task: Task) -> Palette:
    try:
        return resolve_palette([task.palette_path])[0]
    except PaletteError as e:
        raise SimulationError(str(e)) from None


def validate(text, task: Task, path: str | None = None):
    """(Document, error diagnostics as dicts) for the tree against the task's palette, exactly as
    `treewright check` sees it: ``text`` may be a treewright.bt.source.Source (a file as read: BT003 for
    UTF-16, BT001 for a declaration naming no text encoding), and ``path`` resolves its <include>s."""
    if isinstance(text, str):
        doc, diags = check_text(text, task_palette(task), path=path)
    else:
        doc, diags = check_source(text, task_palette(task), path=path)
    errors = [d for d in diags if d.severity == Severity.ERROR]
    return doc, [d.to_dict(doc.parsed.index) for d in errors]


def _attach_included_trees(doc) -> None:
    """Give the executor the <BehaviorTree> elements of the included files (check knows only their IDs),
    as BehaviorTree.CPP's factory loads every included file before it creates the tree. Read as check
    reads them (regular files, size-capped); a file that cannot be read leaves its trees missing, and the
    run then fails with BT.CPP's own "Can't find a tree"."""
    files: dict[str, list[str]] = {}
    for tid, full in getattr(doc, "included_trees", {}).items():
        if tid not in doc.trees:
            files.setdefault(full, []).append(tid)
    for full, ids in files.items():
        try:
            sub = parse_xml(decode(read_regular(full)).text)
        except OSError:
            continue
        if sub.root is None:
            continue
        want = set(ids)
        for c in sub.root:
            if isinstance(c.tag, str) and c.tag == "BehaviorTree" and c.get("ID") in want:
                doc.trees.setdefault(c.get("ID"), c)


def run_seed(doc, task: Task, seed: int, cancel: threading.Event | None = None,
             image_dir: Path | None = None, time_budget_s: float | None = None,
             progress: Callable[[float], None] | None = None, wall_limit_s: float = 20.0) -> SeedResult:
    """One seeded run: build the world, tick the tree with physics in between, judge the result.
    ``wall_limit_s`` bounds every phase together: the world's and the tree's construction count."""
    budget = float(time_budget_s if time_budget_s is not None else task.time_budget_s)
    t0 = time.perf_counter()
    deadline = t0 + wall_limit_s
    world = task.make_world(seed)
    try:
        error = None
        try:
            ex = Executor(doc, world.leaves(), clock=Clock(), deadline=deadline, max_records=MAX_TRACE)
        except ExecutorError as e:
            return SeedResult(seed, False, f"the tree cannot run: {e}", [], "IDLE", False, 0.0,
                              time.perf_counter() - t0, 0, world.scenario, error=str(e))
        except WallTimeExceeded as e:
            msg = f"stopped after {wall_limit_s:g} s of wall time (the limit per seed): {e}"
            return SeedResult(seed, False, msg, [], "IDLE", True, 0.0, time.perf_counter() - t0, 0,
                              world.scenario, error=msg)
        mark = [0.0]

        def step(dt):
            world.step(dt)
            if time.perf_counter() > deadline:
                raise _WallLimit()
            if progress is not None and world.time - mark[0] >= 2.0:  # every 2 s of simulated time
                mark[0] = world.time
                progress(min(1.0, world.time / budget))

        try:
            res = ex.run(step=step, dt=TICK_DT, max_time=budget, cancel=cancel, deadline=deadline)
            outcome = Outcome(res.status.value, res.time, res.timed_out, res.ticks)
        except ExecutorError as e:  # BT.CPP would throw at tick time (missing port, script error)
            error = str(e)
            outcome = Outcome("FAILURE", world.time, False, ex.ticks)
        except (_WallLimit, WallTimeExceeded):
            ex.halt()
            error = (f"stopped after {wall_limit_s:g} s of wall time (the limit per seed), {world.time:.1f} of "
                     f"{budget:g} s simulated, {ex.ticks} ticks: the tree did not finish")
            outcome = Outcome("RUNNING", world.time, True, ex.ticks)
        task_spec = dict(task.spec)
        task_spec["time_budget_s"] = budget
        verdict = judge(task_spec, world, outcome)
        reason = verdict.reason if error is None else (
            error if error.startswith("stopped after") else f"the tree stopped with an error: {error}")
        passed = verdict.passed and error is None
        failed: dict = {}
        for e in world.events:
            if e.kind == "leaf" and e.data.get("status") == "FAILURE":
                key = (e.data.get("line"), e.data.get("node"), e.data.get("reason"))
                if key in failed:
                    failed[key]["count"] += 1
                else:
                    failed[key] = {"line": key[0], "node": key[1], "type": e.data.get("type"), "reason": key[2],
                                   "t": round(e.t, 3), "count": 1}
        failed = list(failed.values())
        trace, omitted = _capped_trace(ex.trace)
        omitted += ex.trace_omitted  # dropped from the middle while the run went on
        result = SeedResult(
            seed, passed, reason, verdict.checks, outcome.status, outcome.timed_out, world.time,
            time.perf_counter() - t0, outcome.ticks, world.scenario,
            trace=trace, trace_omitted=omitted, events=[e.to_dict() for e in world.events if e.kind != "leaf"][:MAX_EVENTS],
            final_state=world.final_state(), failed_nodes=failed, path=[list(p) for p in world.path], error=error,
            order=verdict.order if error is None else None, surplus=verdict.surplus if error is None else None,
        )
        if image_dir is not None:
            image_dir.mkdir(parents=True, exist_ok=True)
            pp = image_dir / f"seed-{seed}-path.png"
            cp = image_dir / f"seed-{seed}-camera.png"
            plot_path(world, pp, f"{task.id} seed {seed}: {'pass' if passed else 'FAIL'}")
            world.snapshot(cp)
            result.images = {"path": pp.name, "camera": cp.name}
        result.wall_time = time.perf_counter() - t0
        return result
    finally:
        world.close()


#: a report keeps at most this many trace events per seed (the first and the last ones) and world events
MAX_TRACE = 4000
MAX_EVENTS = 4000


def _capped_trace(trace) -> tuple[list[dict], int]:
    """(the trace as dicts, how many events were left out of its middle)."""
    if len(trace) <= MAX_TRACE:
        return [_trace(e) for e in trace], 0
    head, tail = MAX_TRACE * 3 // 4, MAX_TRACE // 4
    return [_trace(e) for e in trace[:head]] + [_trace(e) for e in trace[-tail:]], len(trace) - head - tail


def _trace(e) -> dict:
    d = e.to_dict()
    d["start"] = round(d["start"], 3)
    if d["end"] is not None:
        d["end"] = round(d["end"], 3)
    return d


def simulate(text, task_id: str, seeds: list[int] | None = None, progress: Progress | None = None,
             cancel: threading.Event | None = None, report_dir: Path | str | None = None,
             time_budget_s: float | None = None, wall_limit_s: float = WALL_LIMIT_S,
             stop_on_failure: bool = False, path: str | None = None) -> SimulationReport:
    """Run the tree under every seed (default: the task's fixed set). passed = all seeds passed.
    With ``stop_on_failure`` the seeds after the first failing one are not run (a search ranking
    candidates needs no more to reject one).
    ``text`` is the tree's text, or the file as treewright.bt.source read it (then its encoding is judged
    as check judges it); ``path``, the file's path, resolves <include path="..."/> as check does.
    An invalid tree is not simulated: the report has invalid=True and the validator's errors.
    Raises SimulationError (unknown task) and treewright.cancel.Cancelled."""
    try:
        task = load_task(task_id)
    except TaskError as e:
        raise SimulationError(str(e)) from None
    seeds = list(seeds) if seeds else task.seeds
    if report_dir is not None:
        try:
            Path(report_dir).mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise SimulationError(f"cannot write the report to {report_dir}: {e.strerror or e}") from None
    budget = float(time_budget_s if time_budget_s is not None else task.time_budget_s)
    doc, errors = validate(text, task, path=path)
    if errors:
        rep = SimulationReport(task.id, task.name, False, [], budget, diagnostics=errors, invalid=True)
        if report_dir is not None:
            write_report(rep, Path(report_dir))
        return rep
    _attach_included_trees(doc)
    results: list[SeedResult] = []
    img_dir = Path(report_dir) if report_dir is not None else None
    for i, seed in enumerate(seeds):
        if cancel is not None and cancel.is_set():
            raise Cancelled("simulation cancelled")
        label = f"{task.id}: seed {seed} ({i + 1}/{len(seeds)})"
        if progress:
            progress(label, i / len(seeds))

        def within(frac, i=i, label=label):
            progress(f"{label}, {frac * budget:.0f} s simulated", (i + frac) / len(seeds))

        results.append(run_seed(doc, task, seed, cancel=cancel, image_dir=img_dir, time_budget_s=budget,
                                progress=within if progress else None,
                                wall_limit_s=min(20.0, wall_limit_s / len(seeds))))
        if stop_on_failure and not results[-1].passed:
            break
    if progress:
        progress(f"{task.id}: done", 1.0)
    rep = SimulationReport(task.id, task.name, all(r.passed for r in results), results, budget)
    if img_dir is not None:
        head = next((r for r in results if not r.passed), results[0] if results else None)
        imgs = {}
        if head is not None and head.images:
            imgs = {"path.png": img_dir / head.images["path"], "camera.png": img_dir / head.images["camera"]}
        write_report(rep, img_dir, imgs)
    return rep
