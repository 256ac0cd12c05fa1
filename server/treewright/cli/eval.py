"""`treewright eval` (run the cells, write the report) and `--report-only` (rebuild it): argv/stdout around
treewright.eval."""
from __future__ import annotations

import shlex
import sys
from pathlib import Path

from ..errors import UsageError
from ..eval.rayexec import parse_executor
from ..extras import require
from ..gen.api import DEFAULT_ROUNDS, DEFAULT_SAMPLES
from ..gen.grammar import MAX_CHILDREN, MAX_DEPTH
from . import positive_seconds


def _ints(text: str, what: str) -> list[int]:
    try:
        return [int(x) for x in text.replace(" ", "").split(",") if x != ""]
    except ValueError:
        raise UsageError(f"{what}: expected comma-separated integers, got {text!r}") from None


def _names(text: str) -> list[str]:
    return [x.strip() for x in text.split(",") if x.strip()]


def register(sub) -> None:
    e = sub.add_parser(
        "eval", help="reproduce the BTGenBot paper's tables: generate, judge and simulate per cell",
        description="For each model x task x prompt style (zero/one-shot) x mode x seed: generate a tree, judge "
                    "its syntax (Treewright's validator; BehaviorTree.CPP's own loader where the tree's nodes "
                    "allow it), run it in the task's simulation, time each step. One JSON file per finished cell "
                    "in DIR/cells/ (the tree beside it); rerunning skips finished cells. Writes DIR/report.md, "
                    "DIR/report.json and DIR/chart.png.",
        epilog="Modes: raw (unconstrained, no fixes = the paper's ZS/OS), fixed (+ the paper's static analysis "
               "= OS+SA), constrained (grammar-constrained decoding), repair (constrained + check/fix/re-prompt). "
               "Exit codes: 0 all cells done, 1 some cell failed (recorded in its file), 2 usage error.",
    )
    e.add_argument("--model", metavar="NAME|PATH", action="append", default=None,
                   help="a config in models/ or a local model folder (repeatable; default: embedded)")
    e.add_argument("--adapter", metavar="PATH", default=None,
                   help="LoRA adapter folder for every --model ('none': the base model alone); it decodes every "
                        "row unless --mix-adapter is given too")
    e.add_argument("--mix-adapter", metavar="PATH", default=None,
                   help="a second LoRA adapter for the last half of each search's rows (default: the model "
                        "config's, dropped by --adapter; 'none': no mix)")
    e.add_argument("--tasks", default="all", metavar="all|ID,...",
                   help="tasks under tasks/ (ids, unique prefixes or the paper's numbers 1-9; default all)")
    e.add_argument("--shots", default="0,1", metavar="0,1", help="prompt styles: 0 zero-shot, 1 one-shot (default both)")
    e.add_argument("--modes", default="raw,fixed,constrained,repair", metavar="M,...",
                   help="any of raw, fixed, constrained, repair, search (the default generate: --samples candidates ranked with the simulator; default: the first four)")
    e.add_argument("--seed", type=int, action="append", default=None, metavar="N",
                   help="generation seed (repeatable; default 0; matters with --temperature > 0)")
    e.add_argument("--sim-seeds", default=None, metavar="1,2,...",
                   help="simulation seeds for every task (default: each task's own set)")
    e.add_argument("--repair", type=int, default=2, metavar="N", help="repair mode: re-prompts at most (default 2)")
    e.add_argument("--descriptions", metavar="CASES.json", default=None,
                   help="instead of the task grid: generate for each case of this file (a description with its own "
                        "palette, no simulation world) with the default settings and report validity, named actions "
                        "used, structure cues followed and values as written (open.md, open.json in -o; example: "
                        "docs/eval/open/cases.json)")
    e.add_argument("--samples", type=int, default=DEFAULT_SAMPLES, metavar="K",
                   help=f"search mode: candidates per cell (default {DEFAULT_SAMPLES}, as treewright generate)")
    e.add_argument("--no-cover", action="store_true",
                   help="generate as `treewright generate --no-cover` (the top control may close before every named action is in)")
    e.add_argument("--no-draft", action="store_true",
                   help="generate as `treewright generate --no-draft` (search mode: only the decoded trees are ranked)")
    e.add_argument("--rounds", type=int, default=DEFAULT_ROUNDS, metavar="N",
                   help=f"search mode: batches at most, as `treewright generate --rounds` (default {DEFAULT_ROUNDS})")
    e.add_argument("--no-verdict-edits", action="store_true",
                   help="generate as `treewright generate --no-verdict-edits` (search mode: no edits by the simulator's verdicts)")
    e.add_argument("--max-new-tokens", type=int, default=768)
    e.add_argument("--max-depth", type=int, default=MAX_DEPTH, help=f"grammar: node levels under <BehaviorTree> (default {MAX_DEPTH})")
    e.add_argument("--max-children", type=int, default=MAX_CHILDREN, help=f"grammar: children per control node (default {MAX_CHILDREN})")
    e.add_argument("--temperature", type=float, default=0.0, help="0: greedy (default)")
    e.add_argument("--time-budget", type=positive_seconds, default=None, metavar="S",
                   help="seconds per generation call (the best tree so far is judged)")
    e.add_argument("--device", default=None, help="cpu, cuda, cuda:N (default: cuda if present)")
    e.add_argument("--dtype", default=None, help="float32, bfloat16, float16, 8bit")
    e.add_argument("--workers", type=int, default=None, metavar="N",
                   help="run cells in N processes (each loads the model once; default 1); with --executor ray: "
                        "N Ray workers (default: as many as the cluster's CPUs hold, --threads CPUs each)")
    e.add_argument("--executor", default="local", metavar="local|ray[=ADDRESS]",
                   help="local (default: this machine's processes) or ray: every group of cells as a Ray task on a "
                        "local Ray instance started for the run, or on the cluster at ADDRESS (ray=auto, "
                        "ray=HOST:6379, ray=ray://HOST:10001); needs the [ray] extra")
    e.add_argument("--threads", type=int, default=None, metavar="T", help="torch threads per worker (default cores/N)")
    e.add_argument("--retry-failed", action="store_true", help="recompute cells recorded as failed")
    e.add_argument("--report-only", action="store_true", help="only rebuild the report from DIR/cells")
    e.add_argument("-o", "--output", required=True, metavar="DIR", help="evaluation folder (cells/, report.*)")
    e.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    e.set_defaults(func=run_eval_command)


def _command_line(args, opts) -> str:
    parts = ["treewright", "eval"]
    for m in opts.models:
        parts += ["--model", m]
    if opts.adapter is not None:
        parts += ["--adapter", opts.adapter]
    if opts.mix_adapter is not None:
        parts += ["--mix-adapter", opts.mix_adapter]
    parts += ["--tasks", "all" if args.tasks == "all" else ",".join(opts.tasks)]
    parts += ["--shots", ",".join(map(str, opts.shots)), "--modes", ",".join(opts.modes)]
    for s in opts.seeds:
        parts += ["--seed", str(s)]
    if opts.sim_seeds:
        parts += ["--sim-seeds", ",".join(map(str, opts.sim_seeds))]
    if not opts.cover:
        parts += ["--no-cover"]
    if not opts.draft:
        parts += ["--no-draft"]
    if opts.rounds != DEFAULT_ROUNDS:
        parts += ["--rounds", str(opts.rounds)]
    if not opts.verdict_edits:
        parts += ["--no-verdict-edits"]
    if opts.repair != 2:
        parts += ["--repair", str(opts.repair)]
    if opts.max_new_tokens != 768:
        parts += ["--max-new-tokens", str(opts.max_new_tokens)]
    if (opts.max_depth, opts.max_children) != (MAX_DEPTH, MAX_CHILDREN):
        parts += ["--max-depth", str(opts.max_depth), "--max-children", str(opts.max_children)]
    if opts.temperature:
        parts += ["--temperature", str(opts.temperature)]
    if opts.time_budget_s:
        parts += ["--time-budget", str(opts.time_budget_s)]
    if opts.executor != "local":
        parts += ["--executor", opts.executor]
    if opts.workers != (1 if opts.executor == "local" else 0):
        parts += ["--workers", str(opts.workers)]
    parts += ["-o", args.output]
    return shlex.join(parts)


def _run_descriptions(args) -> int:
    from ..eval.openset import OpenSetError, run_open  # the harness loads for `eval` only (see run_eval_command)

    try:
        rep = run_open(args.descriptions, args.output, samples=max(1, args.samples), seed=(args.seed or [0])[0],
                       model=(args.model or ["embedded"])[0], adapter=args.adapter, mix_adapter=args.mix_adapter, cover=not args.no_cover,
                       rounds=max(1, args.rounds), draft=not args.no_draft,
                       progress=None if args.quiet else (lambda m: print(f"[treewright eval] {m}", file=sys.stderr, flush=True)))
    except OpenSetError as e:
        raise UsageError(str(e)) from e
    s = rep["summary"]
    print(f"{s['cases']} cases: valid {s['valid']}, every named action used {s['every_action_used']}, structure cues "
          f"{s['cues'][0]}/{s['cues'][1]}, values {s['values'][0]}/{s['values'][1]}; report {args.output}/open.md")
    return 0


def run_eval_command(args) -> int:
    # the evaluation harness (its runner imports the simulator and the generator) loads for `eval` only
    from ..eval.cells import model_label
    from ..eval.report import build_report
    from ..eval.runner import EvalError, EvalOptions, model_identity, run_eval

    out = args.output
    if args.descriptions:
        return _run_descriptions(args)
    if args.report_only:
        if not (Path(out) / "cells").is_dir():
            raise UsageError(f"{out}/cells does not exist: nothing to report (run `treewright eval -o {out}` first)")
        rep = build_report(out)
        c = rep["counts"]
        print(f"report: {out}/report.md ({c['done']} of {c['planned']} planned cells done, {c['failed']} failed)")
        return 0
    if args.workers is not None and args.workers < 1:
        raise UsageError("--workers must be at least 1")
    try:
        executor = parse_executor(args.executor)
    except ValueError as e:
        raise UsageError(str(e)) from e
    if executor.kind == "ray":
        require("ray")  # a missing extra: one line that says which to install (treewright.cli.main), before any cell
    workers = args.workers if args.workers is not None else (1 if executor.kind == "local" else 0)
    opts = EvalOptions(
        out_dir=out, models=args.model or ["embedded"], adapter=args.adapter, mix_adapter=args.mix_adapter,
        tasks=[] if args.tasks.strip() == "all" else _names(args.tasks), shots=_ints(args.shots, "--shots"),
        modes=_names(args.modes), seeds=args.seed if args.seed is not None else [0],
        sim_seeds=_ints(args.sim_seeds, "--sim-seeds") if args.sim_seeds else None, repair=max(0, args.repair),
        samples=max(1, args.samples),
        max_new_tokens=args.max_new_tokens, temperature=args.temperature, time_budget_s=args.time_budget,
        device=args.device, dtype=args.dtype, workers=workers, executor=str(executor), retry_failed=args.retry_failed,
        threads=args.threads, cover=not args.no_cover, draft=not args.no_draft, verdict_edits=not args.no_verdict_edits, rounds=max(1, args.rounds), max_depth=args.max_depth, max_children=args.max_children,
    )

    def log(msg):
        if not args.quiet:
            print(f"[treewright eval] {msg}", file=sys.stderr, flush=True)

    meta = {"command": _command_line(args, opts), "settings": opts.settings()}
    try:
        summary = run_eval(opts, progress=not args.quiet, log=log)
        identities = {model_label(m, opts.adapter): model_identity(m, opts.adapter, opts.mix_adapter) for m in opts.models}
    except EvalError as e:
        raise UsageError(str(e)) from e
    except KeyboardInterrupt:
        if (Path(out) / "cells").is_dir():  # the finished cells are kept: report them
            build_report(out, meta)
            log(f"interrupted; finished cells are kept and reported in {out}/report.md; rerun to resume")
        raise
    except OSError as e:
        raise UsageError(f"cannot write into {out}: {e.strerror or e}") from e
    rep = build_report(out, dict(meta, identities=identities))
    c = rep["counts"]
    print(f"{summary['ran']} cell(s) run ({summary['failed']} failed), {summary['skipped']} already done, "
          f"in {summary['seconds']:.0f} s; report: {out}/report.md ({c['done']} of {c['planned']} planned cells done)")
    return 1 if summary["failed"] else 0
