"""Run the cells of an evaluation: generate, judge (validator, BT.CPP loader, simulation), time
each step, write one JSON file per cell. Resumable, failure-tolerant, optionally in parallel
processes (each loads the model once).

Cells of one group (model, task, shots, seed) run in one job because they share generations:
``raw`` and ``fixed`` judge the same unconstrained answer (before / after the paper's fixes),
``constrained`` is the first attempt of the grammar-constrained call whose final answer is
``repair``'s (greedy decoding: the first attempt of a repair call is exactly the constrained
answer). Each cell records which generation it used and with whom it shared it.
"""
from __future__ import annotations

import hashlib
import json
import os
import platform
import threading
import time
import traceback
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable

from .. import __version__
from ..cancel import Cancelled
from ..fix import fix_all
from ..gen.api import DEFAULT_ROUNDS, DEFAULT_SAMPLES, GenerationRequest, extract_tree, generate
from ..gen.backend import ModelError, default_quantize, resolve_model
from ..gen.grammar import MAX_CHILDREN, MAX_DEPTH, GrammarOptions
from ..lifeline import die_with_parent
from ..sim.api import task_palette
from ..sim.tasks import load_task
from ..taskdir import task_ids
from .cells import CELL_FORMAT, GENERATION_OF, Cell, CellStore, plan, write_atomic
from .judge import judge_btcpp, judge_simulation, judge_validator
from .rayexec import RayUnavailable, parse_executor, run_on_ray


@dataclass
class EvalOptions:
    out_dir: str
    models: list[str] = field(default_factory=lambda: ["embedded"])
    adapter: str | None = None
    mix_adapter: str | None = None  # None: the model config's (an --adapter drops it); "none": no mix
    tasks: list[str] = field(default_factory=list)
    shots: list[int] = field(default_factory=lambda: [0, 1])
    modes: list[str] = field(default_factory=lambda: ["raw", "fixed", "constrained", "repair"])
    seeds: list[int] = field(default_factory=lambda: [0])
    sim_seeds: list[int] | None = None  # None: each task's own seeds
    repair: int = 2
    samples: int = DEFAULT_SAMPLES  # candidates per search cell (mode "search"), as `treewright generate`
    max_new_tokens: int = 768
    temperature: float = 0.0
    time_budget_s: float | None = None  # per generate() call
    device: str | None = None
    dtype: str | None = None
    workers: int = 1  # local: processes; ray: Ray workers (0: as many as the cluster's CPUs hold)
    executor: str = "local"  # local | ray | ray=ADDRESS (rayexec.parse_executor); never changes a cell's result
    retry_failed: bool = False
    threads: int | None = None  # torch threads per worker (default: cores / workers)
    max_depth: int = MAX_DEPTH  # grammar bounds (constrained / repair modes), as `treewright generate`
    max_children: int = MAX_CHILDREN
    max_value_chars: int = 48
    max_ws: int = 40
    cover: bool = True  # decode.CoverGuard, as `treewright generate` (--no-cover)
    rounds: int = DEFAULT_ROUNDS  # search mode: batches at most (gen/api.py, --rounds)
    verdict_edits: bool = True  # search mode: edits by the simulator's verdicts (--no-verdict-edits)
    draft: bool = True  # search mode: the rule-based draft ranked with the decoded trees (--no-draft)

    def settings(self) -> dict:
        """What changes a cell's result besides its key (part of the fingerprint)."""
        return {"sim_seeds": self.sim_seeds, "repair": self.repair, "samples": self.samples, "max_new_tokens": self.max_new_tokens,
                "temperature": self.temperature, "time_budget_s": self.time_budget_s,
                "grammar": {"max_depth": self.max_depth, "max_children": self.max_children,
                            "max_value_chars": self.max_value_chars, "max_ws": self.max_ws}, "cover": self.cover,
                "verdict_edits": self.verdict_edits, "rounds": self.rounds, "draft": self.draft}


class EvalError(Exception):
    """A bad evaluation request (unknown model, task, mode): a clear message."""


# --- fingerprints ------------------------------------------------------------------------------

def _file_hash(p: Path, limit: int | None = None) -> str | None:
    """sha256 of a file (of its size and first ``limit`` bytes when given: big weights files)."""
    try:
        h = hashlib.sha256()
        with open(p, "rb") as fh:
            if limit is not None:
                h.update(str(os.fstat(fh.fileno()).st_size).encode())
                h.update(fh.read(limit))
            else:
                for chunk in iter(lambda: fh.read(1 << 20), b""):
                    h.update(chunk)
        return h.hexdigest()[:16]
    except OSError:
        return None


def model_identity(model: str, adapter: str | None, mix_adapter: str | None = None) -> dict:
    """The resolved model (no loading): config, base, adapter and the adapter weights' hash (and the mix
    adapter's)."""
    try:
        spec = resolve_model(model, adapter, mix_adapter)
        decode_weights = default_quantize()
    except ModelError as e:
        raise EvalError(str(e)) from e
    d = spec.to_dict()
    # the weights' format for decoding (fp32 or bf16 by the CPU, TREEWRIGHT_QUANTIZE): it can change the tokens
    d["decode_weights"] = decode_weights
    if spec.base is not None:
        d["base_config_sha256"] = _file_hash(spec.base / "config.json")
        d["base_weights_head_sha256"] = next((h for h in (_file_hash(spec.base / n, 4 << 20) for n in
                                                     ("model.safetensors", "model.safetensors.index.json")) if h), None)
    if spec.adapter is not None:
        d["adapter_sha256"] = next((h for h in (_file_hash(spec.adapter / n) for n in
                                                ("adapter_model.safetensors", "adapter_model.bin")) if h), None)
    if spec.mix_adapter is not None:
        d["mix_adapter_sha256"] = _file_hash(spec.mix_adapter / "adapter_model.safetensors")
    return d


def fingerprint(identity: dict, opts: EvalOptions) -> str:
    """Same model files and settings -> same fingerprint, on any machine (paths are left out)."""
    model = {k: v for k, v in identity.items() if k not in ("base", "adapter", "mix_adapter")}
    blob = json.dumps({"model": model, "settings": opts.settings()}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


# --- one group of cells --------------------------------------------------------------------------

class _GenerationFailed(Exception):
    """(message, traceback) of the generation a cell depends on."""


def _tb() -> str:
    return "".join(traceback.format_exc().splitlines(True)[-12:])


def _request(cell: Cell, opts: EvalOptions, constrain: bool, repair: int, samples: int = 1):
    search = samples > 1
    return GenerationRequest(
        task_id=cell.task, model=cell.model, adapter=cell.adapter, mix_adapter=opts.mix_adapter, shots=cell.shots, constrain=constrain,
        repair=repair, seed=cell.seed, samples=samples, simulate=search, sim_seeds=opts.sim_seeds if search else None,
        temperature=opts.temperature, max_new_tokens=opts.max_new_tokens,
        device=opts.device, dtype=opts.dtype, time_budget_s=opts.time_budget_s, cover=opts.cover,
        verdict_edits=opts.verdict_edits, rounds=opts.rounds, draft=opts.draft, grammar=GrammarOptions(max_depth=max(1, opts.max_depth), max_children=max(1, opts.max_children),
                               max_value_chars=max(1, opts.max_value_chars), max_ws=max(0, opts.max_ws)),
    )


def _generation_info(res, attempts, kind: str) -> dict:
    a0 = attempts[0]
    return {
        "kind": kind, "attempts": len(attempts), "stop": [a.stop for a in attempts],
        "prompt_tokens": sum(a.prompt_tokens for a in attempts), "new_tokens": sum(a.new_tokens for a in attempts),
        "errors_per_attempt": [a.errors for a in attempts], "fixes_in_loop": [f for a in attempts for f in a.fixes],
        "prompt_style": res.model.get("prompt_style"), "first_attempt_stop": a0.stop,
    }


def _extraction(raw: str, tree: str) -> str:
    """How the judged XML relates to the model's answer (raw mode judges the XML inside the answer)."""
    r = raw.strip()
    if r == tree.strip():
        return "as given"
    if "<root" not in r and "<BehaviorTree" in r:
        return "wrapped in <root>"
    return "cut out of the answer"


def run_group(cells: list[Cell], opts: EvalOptions, fp: str, identity: dict,
              on_cell: Callable[[Cell, dict], None] | None = None,
              cancel: threading.Event | None = None,
              on_progress: Callable[[str], None] | None = None) -> list[dict]:
    """Run the given cells (all of one group), write each cell's file, return the records."""
    store = CellStore(opts.out_dir)
    want = {c.mode: c for c in cells}
    gens: dict[str, tuple] = {}  # kind -> (GenerationResult | None, error, traceback, call seconds)
    sims: dict[str, tuple[str, dict]] = {}  # tree text -> (key of the cell that simulated it, summary)
    palette = None
    records = []

    def generation(kind: str):
        if kind in gens:
            return gens[kind]
        t0 = time.perf_counter()
        try:
            if kind == "free":
                req = _request(cells[0], opts, constrain=False, repair=0)
            elif kind == "search":
                req = _request(cells[0], opts, constrain=True, repair=opts.repair, samples=opts.samples)
            else:
                req = _request(cells[0], opts, constrain=True, repair=opts.repair if "repair" in want else 0)
            label = f"{cells[0].task} {cells[0].shots}shot {'unconstrained' if kind == 'free' else 'constrained'}"
            prog = (lambda msg, frac=None: on_progress(f"{label}: {msg}")) if on_progress else None
            res = generate(req, progress=prog, cancel=cancel)
            gens[kind] = (res, None, None, time.perf_counter() - t0)
        except KeyboardInterrupt:
            raise
        except Exception as e:  # noqa: BLE001 - recorded in the cells, never fatal
            if isinstance(e, Cancelled):
                raise
            gens[kind] = (None, f"{type(e).__name__}: {e}", _tb(), time.perf_counter() - t0)
        return gens[kind]

    for mode in [m for m in ("raw", "fixed", "constrained", "repair", "search") if m in want]:
        cell = want[mode]
        kind = GENERATION_OF[mode]
        rec = {
            "format": CELL_FORMAT, "key": cell.key, "cell": cell.to_dict(), "status": "done", "error": None,
            "fingerprint": fp, "model_identity": identity, "settings": opts.settings(),
            "treewright_version": __version__, "host": platform.node(), "pid": os.getpid(),
            "started_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        }
        timing: dict = {}
        tree = raw = None
        t_cell = time.perf_counter()
        try:
            res, err, tb, call_s = generation(kind)
            if err is not None:
                raise _GenerationFailed(f"generation failed: {err}", tb)
            if palette is None:
                palette = task_palette(load_task(cell.task))
            shared = [want[m].key for m in want if GENERATION_OF[m] == kind and m != mode]
            if mode in ("raw", "fixed", "constrained"):
                used = res.attempts[:1]
                raw = used[0].raw
                tree = extract_tree(raw)
            else:  # repair and search: the loop's final tree
                used = res.attempts
                raw = res.attempts[-1].raw
                tree = res.text
            gen = _generation_info(res, used, kind)
            if mode == "search" and res.selection:
                gen["selection"] = {k: v for k, v in res.selection.items() if k != "candidates"}
            if mode not in ("repair", "search"):
                gen["extraction"] = _extraction(raw, tree)
            gen["shared_with"] = shared
            gen["model"] = res.model
            timing["model_load_s"] = res.timing.get("load_s")
            timing["generate_call_s"] = round(call_s, 3)
            timing["decode_s"] = round(sum(a.seconds for a in used), 3)
            timing["tokens_per_s"] = round(gen["new_tokens"] / max(1e-9, timing["decode_s"]), 2)
            if mode == "fixed":
                t0 = time.perf_counter()
                fr = fix_all(tree, palette, profile="paper")
                timing["fix_s"] = round(time.perf_counter() - t0, 4)
                gen["fixes"] = list(fr.applied)
                tree = fr.text
            rec["generation"] = gen
            v = judge_validator(tree, palette)
            timing["validate_s"] = v["seconds"]
            b = judge_btcpp(tree, palette)
            timing["btcpp_s"] = b["seconds"]
            rec["syntax"] = {"validator": v, "btcpp": b}
            if cancel is not None and cancel.is_set():
                raise Cancelled()
            if tree in sims:
                other, s = sims[tree]
                rec["simulation"] = dict(s, shared_with=other)
                timing["simulate_s"] = 0.0
            else:
                s = judge_simulation(tree, cell.task, opts.sim_seeds, cancel=cancel)
                sims[tree] = (cell.key, s)
                rec["simulation"] = s
                timing["simulate_s"] = s["seconds"]
        except KeyboardInterrupt:
            raise
        except Exception as e:  # noqa: BLE001 - a failing cell is recorded, not fatal
            if isinstance(e, Cancelled):
                raise
            rec["status"] = "error"
            if isinstance(e, _GenerationFailed):
                rec["error"], rec["traceback"] = e.args
            else:
                rec["error"] = f"{type(e).__name__}: {e}"
                rec["traceback"] = _tb()
        timing["cell_s"] = round(time.perf_counter() - t_cell, 3)
        timing["total_s"] = round(sum(timing.get(k) or 0.0 for k in ("decode_s", "fix_s", "validate_s", "btcpp_s",
                                                                       "simulate_s")), 3)
        rec["timing"] = timing
        store.write(cell, rec, tree, raw)
        records.append(rec)
        if on_cell is not None:
            on_cell(cell, rec)
    return records


# --- worker processes --------------------------------------------------------------------------

def _init_worker(threads: int | None, parent_pid: int | None = None, from_main_thread: bool = False) -> None:
    """Each pool process: dies with the evaluation (a killed `treewright eval` leaves no worker running)."""
    import warnings

    die_with_parent(parent_pid, kernel_signal=from_main_thread)

    warnings.filterwarnings("ignore")
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    os.environ.setdefault("TOKENIZERS_PARALLELISM", "false")
    if threads:
        import torch

        torch.set_num_threads(threads)


def _worker_group(cells_d: list[dict], opts_d: dict, fp: str, identity: dict) -> list[dict]:
    cells = [Cell.from_dict(d) for d in cells_d]
    return run_group(cells, EvalOptions(**opts_d), fp, identity)


def _crash_record(cell: Cell, fp: str, identity: dict, opts: EvalOptions, why: str) -> dict:
    rec = {"format": CELL_FORMAT, "key": cell.key, "cell": cell.to_dict(), "status": "error",
           "error": why, "fingerprint": fp, "model_identity": identity, "settings": opts.settings(),
           "treewright_version": __version__, "host": platform.node(), "timing": {}}
    CellStore(opts.out_dir).write(cell, rec, None)
    return rec


# --- the whole evaluation ----------------------------------------------------------------------

def resolve_tasks(spec: list[str] | None) -> list[str]:
    known = task_ids()
    if not spec or spec == ["all"]:
        return known
    bad = [t for t in spec if t not in known]
    if bad:
        # also accept the paper's task numbers (1..9) and unique prefixes
        out = []
        for t in spec:
            m = [k for k in known if k == t or k.startswith(f"t{t}-") or k.startswith(t)]
            if len(m) != 1:
                raise EvalError(f"unknown task {t!r} (known: {', '.join(known)})")
            out.append(m[0])
        return out
    return list(spec)


def update_plan(out_dir: Path, cells: list[Cell]) -> None:
    """DIR/plan.json: every cell any run into DIR asked for (the report counts done of planned)."""
    p = out_dir / "plan.json"
    try:
        old = json.loads(p.read_text())
        keys = {c["key"]: c for c in old.get("cells", [])}
    except (OSError, ValueError):
        keys = {}
    for c in cells:
        keys[c.key] = dict(c.to_dict(), key=c.key)
    write_atomic(p, json.dumps({"cells": sorted(keys.values(), key=lambda c: c["key"])}, indent=1))


def run_eval(opts: EvalOptions, progress: bool = True, log: Callable[[str], None] | None = None) -> dict:
    """Plan, skip finished cells, run the rest (in-process or in worker processes), return a summary."""
    out_dir = Path(opts.out_dir)
    opts.tasks = resolve_tasks(opts.tasks)
    try:
        cells = plan(opts.models, opts.tasks, opts.shots, opts.modes, opts.seeds, opts.adapter)
    except ValueError as e:
        raise EvalError(str(e)) from e
    if not cells:
        raise EvalError("nothing to evaluate (no model, task, shot style, mode or seed selected)")
    identities = {m: model_identity(m, opts.adapter, opts.mix_adapter) for m in opts.models}
    fps = {m: fingerprint(identities[m], opts) for m in opts.models}
    out_dir.mkdir(parents=True, exist_ok=True)
    update_plan(out_dir, cells)
    store = CellStore(out_dir)
    todo = [c for c in cells if not store.is_done(c, fps[c.model], opts.retry_failed)]
    stale = [c for c in todo if store.load(c) is not None]
    if log and stale:
        log(f"{len(stale)} cell(s) were computed with another model, adapter or settings (or failed, with "
            "--retry-failed): recomputing them")
    groups: dict[tuple, list[Cell]] = {}
    for c in todo:
        groups.setdefault(c.group, []).append(c)
    summary = {"planned": len(cells), "skipped": len(cells) - len(todo), "ran": 0, "failed": 0,
               "seconds": 0.0}
    try:
        executor = parse_executor(opts.executor)
    except ValueError as e:
        raise EvalError(str(e)) from e
    if log:
        workers = "Ray" if executor.kind == "ray" else f"{max(1, opts.workers)} worker(s)"
        log(f"{len(cells)} cells planned, {summary['skipped']} already done, {len(todo)} to run "
            f"in {len(groups)} job(s), {workers}; cells in {store.dir}")
    t0 = time.time()
    from tqdm import tqdm

    bar = tqdm(total=len(todo), unit="cell", disable=not progress or not todo, dynamic_ncols=True)

    def done(cell: Cell, rec: dict) -> None:
        summary["ran"] += 1
        summary["failed"] += rec.get("status") != "done"
        sim = rec.get("simulation") or {}
        bar.set_postfix_str(f"{cell.task} {cell.shots}shot {cell.mode}: "
                            f"{'ERROR' if rec.get('status') != 'done' else ('pass' if sim.get('passed') else 'fail')}")
        bar.update(1)

    try:
        if executor.kind == "ray":
            if groups:
                _run_groups_on_ray(executor, list(groups.values()), opts, fps, identities, done, log)
        elif max(1, opts.workers) == 1 or len(groups) == 1:
            if opts.threads:
                _init_worker(opts.threads)
            cancel = threading.Event()
            def note(msg: str) -> None:
                bar.set_postfix_str(msg[:70], refresh=True)

            for g in groups.values():
                run_group(g, opts, fps[g[0].model], identities[g[0].model], on_cell=done, cancel=cancel,
                          on_progress=note if progress else None)
        else:
            import multiprocessing as mp

            n = min(opts.workers, len(groups))
            threads = opts.threads or max(1, (os.cpu_count() or 1) // n)
            opts_d = asdict(opts)
            with ProcessPoolExecutor(max_workers=n, mp_context=mp.get_context("spawn"),
                                     initializer=_init_worker,
                                     initargs=(threads, os.getpid(),
                                               threading.current_thread() is threading.main_thread())) as pool:
                futs = {pool.submit(_worker_group, [c.to_dict() for c in g], opts_d, fps[g[0].model],
                                    identities[g[0].model]): g for g in groups.values()}
                try:
                    for fut in as_completed(futs):
                        g = futs[fut]
                        try:
                            recs = fut.result()
                        except Exception as e:  # noqa: BLE001 - a dead worker: record its cells
                            recs = [_crash_record(c, fps[c.model], identities[c.model], opts,
                                                  f"worker process failed: {type(e).__name__}: {e}") for c in g]
                        for c, r in zip(g, recs):
                            done(c, r)
                except KeyboardInterrupt:
                    pool.shutdown(wait=False, cancel_futures=True)
                    raise
    finally:
        bar.close()
        summary["seconds"] = round(time.time() - t0, 1)
    return summary


def _run_groups_on_ray(executor, groups: list[list[Cell]], opts: EvalOptions, fps: dict, identities: dict,
                       done: Callable[[Cell, dict], None], log: Callable[[str], None] | None) -> None:
    """Every group as a Ray task (rayexec); the cell files come back and are written into DIR/cells."""
    store = CellStore(opts.out_dir)

    def on_result(i: int, pid: int | None, files: dict[str, str] | None, why: str | None) -> None:
        g = groups[i]
        if files is not None:
            store.import_files(files)
        for c in g:
            rec = store.load(c) if files is not None else None
            if rec is None:
                rec = _crash_record(c, fps[c.model], identities[c.model], opts, why or "the Ray task returned no file for this cell")
            done(c, rec)

    threads = opts.threads or 1
    try:
        run_on_ray(executor, [[c.to_dict() for c in g] for g in groups], asdict(opts), job=run_cells_portable,
                   on_result=on_result, workers=max(0, opts.workers), cpus_per_worker=threads,
                   gpus_per_worker=1 if (opts.device or "").startswith("cuda") else 0,
                   init=_init_worker, init_args=(threads,), log=log)
    except RayUnavailable as e:
        raise EvalError(str(e)) from e


# --- for outside schedulers (Ray, Slurm, ...): one job = one group of cells, files in, files out --------

def groups_of(cells: list[Cell]) -> list[list[Cell]]:
    """The cells grouped into jobs (cells of a group share their generations), in plan order."""
    out: dict[tuple, list[Cell]] = {}
    for c in cells:
        out.setdefault(c.group, []).append(c)
    return list(out.values())


def run_cells_portable(cell_dicts: list[dict], opts_dict: dict) -> dict[str, str]:
    """Run one group of cells on any machine with the repository, its venv and the model files;
    return the cell files {file name: text} (JSON record, tree, raw answer) for the driver to write
    into its DIR/cells with CellStore.import_files. Needs no shared file system."""
    import tempfile

    cells = [Cell.from_dict(d) for d in cell_dicts]
    with tempfile.TemporaryDirectory(prefix="treewright-eval-") as tmp:
        opts = EvalOptions(**dict(opts_dict, out_dir=tmp, workers=1))
        identity = model_identity(cells[0].model, cells[0].adapter, opts.mix_adapter)
        run_group(cells, opts, fingerprint(identity, opts), identity)
        return {p.name: p.read_text(encoding="utf-8") for p in sorted(Path(tmp, "cells").iterdir()) if p.is_file()}
