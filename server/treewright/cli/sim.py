"""`treewright simulate`: run a tree in a task's PyBullet world under the task's seeds."""
from __future__ import annotations

import json
import sys
from pathlib import Path

from ..errors import UsageError
from ..taskdir import is_id
from . import positive_seconds
from .check import read_input


def register(sub) -> None:
    p = sub.add_parser(
        "simulate",
        help="run a tree in a task's PyBullet world and say whether the robot did the job",
        description=(
            "Validate FILE against the task's palette, then run it headless in the task's PyBullet world under "
            "every seed of the task (or the seeds given) and judge the whole job. Exit 0: the task succeeded "
            "under all seeds; 1: it failed under at least one; 2: usage or I/O error, or an invalid tree "
            "(the validator's errors are printed and nothing is simulated)."
        ),
    )
    p.add_argument("--task", metavar="ID|DIR",
                   help="task id, e.g. t1-navigation (tasks/, then the folders in $TREEWRIGHT_TASKS), or a folder "
                        "holding task.json; default: the task named in the file by a comment "
                        "<!-- treewright-task: ID -->")
    p.add_argument("--seed", type=int, action="append", default=None, metavar="N",
                   help="run only this seed (repeat for several); default: the task's fixed seed set")
    p.add_argument("--json", action="store_true", help="print the whole report as JSON")
    p.add_argument("--report", metavar="DIR",
                   help="write report.json, path.png (top-down path) and camera.png (snapshot), per seed too")
    p.add_argument("--time-budget", type=positive_seconds, metavar="S",
                   help="simulated seconds before a tree that never ends is stopped (default: the task's)")
    p.add_argument("--progress", action="store_true", help="print progress to stderr")
    p.add_argument("file", metavar="FILE", help="the tree ('-' reads standard input)")
    p.set_defaults(func=run_simulate)


def run_simulate(args) -> int:
    # the simulator (its engine, worlds and report) loads when a tree is simulated, not for every command
    from ..sim.api import SimulationError, simulate, task_from_text

    src = read_input(args.file)
    task_id = args.task or task_from_text(src.text)
    if not task_id:
        raise UsageError("say which task: --task ID or --task DIR, or a comment <!-- treewright-task: ID --> in the file")
    if not args.task:
        if not is_id(task_id):  # a file names a task by ID only: never a path it could climb out with
            raise UsageError(f"the comment <!-- treewright-task: {task_id} --> must name a task ID (a folder name, "
                             "without '/' or '..'); give a task folder with --task DIR")
    progress = None
    if args.progress:
        def progress(msg, frac):
            print(f"[{'' if frac is None else f'{frac:4.0%}'}] {msg}", file=sys.stderr)
    try:
        rep = simulate(src, task_id, seeds=args.seed, progress=progress, path=None if args.file == "-" else args.file,
                       report_dir=Path(args.report) if args.report else None, time_budget_s=args.time_budget)
    except SimulationError as e:
        raise UsageError(str(e)) from None
    except OSError as e:  # the report could not be written (disk full, quota, ...)
        if args.report and (e.filename is None or str(e.filename).startswith(str(Path(args.report)))):
            raise UsageError(f"cannot write the report to {args.report}: {e.strerror or e}") from None
        raise
    if args.json:
        print(json.dumps(rep.to_dict(), indent=1))
    elif rep.invalid:
        name = "<stdin>" if args.file == "-" else args.file
        for d in rep.diagnostics:
            print(f"{name}:{d['line']}:{d['column']}: {d['severity']} {d['code']}: {d['message']}", file=sys.stderr)
        print(f"treewright simulate: not simulated: {rep.reason}", file=sys.stderr)
    else:
        print("\n".join(rep.summary_lines()))
        for f in rep.failed_nodes[:10]:
            print(f"  seed {f['seed']}: line {f['line']}: {f['node']} failed: {f['reason']}")
        if args.report:
            print(f"report: {Path(args.report) / 'report.json'}")
    if rep.invalid:
        return 2
    return 0 if rep.passed else 1
