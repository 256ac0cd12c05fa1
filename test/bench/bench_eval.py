"""Cost of judging one evaluation cell, without generation: validator, BT.CPP loader and simulation
(every seed of the task) on each task's reference tree, plus the report rebuild for N synthetic cells.

    .venv/bin/python test/bench/bench_eval.py [--tasks t1-navigation,...] [--sim-seeds 1,2] [--cells 720]

Prints seconds per step and the ratio of simulation to validation in the same process; the
generation side is measured by the gen benchmark (test/bench/bench_gen.py)."""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "server"))

from treewright.bt.palette import Palette  # noqa: E402
from treewright.eval.cells import Cell, CellStore  # noqa: E402
from treewright.eval.judge import judge_btcpp, judge_simulation, judge_validator  # noqa: E402
from treewright.eval.report import build_report  # noqa: E402
from treewright.taskdir import task_dir, task_ids, task_palette  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tasks", default="all")
    ap.add_argument("--sim-seeds", default=None)
    ap.add_argument("--cells", type=int, default=720, help="synthetic cells for the report rebuild")
    a = ap.parse_args()
    tasks = task_ids() if a.tasks == "all" else a.tasks.split(",")
    seeds = [int(s) for s in a.sim_seeds.split(",")] if a.sim_seeds else None
    print(f"{'task':32} {'validate ms':>11} {'BT.CPP ms':>10} {'simulate s':>10} {'seeds':>5} {'sim/validate':>12}")
    total_sim = 0.0
    for t in tasks:
        tree = (task_dir(t) / "reference.xml").read_text()
        pal = Palette.from_files([task_palette(t)])
        t0 = time.perf_counter()
        for _ in range(20):
            v = judge_validator(tree, pal)
        val = (time.perf_counter() - t0) / 20
        b = judge_btcpp(tree, pal)
        s = judge_simulation(tree, t, seeds)
        total_sim += s["seconds"]
        bt = "n/a" if b["status"] == "n/a" else f"{1000 * b['seconds']:.2f}"
        print(f"{t:32} {1000 * val:11.2f} {bt:>10} {s['seconds']:10.2f} {s['seeds_run']:5d} {s['seconds'] / val:12.0f}"
              f"  {'pass' if s['passed'] else 'FAIL: ' + s['reason'][:60]}  valid={v['ok']}")
    print(f"simulation of every reference tree: {total_sim:.1f} s")

    with tempfile.TemporaryDirectory() as tmp:
        store = CellStore(tmp)
        for i in range(a.cells):
            c = Cell("bench", tasks[i % len(tasks)], i % 2, ("raw", "fixed", "constrained", "repair")[(i // 2) % 4], i // 8)
            rec = {"format": 1, "key": c.key, "cell": c.to_dict(), "status": "done", "error": None,
                   "syntax": {"validator": {"ok": i % 3 == 0, "errors": i % 3}, "btcpp": {"status": "n/a"}},
                   "simulation": {"passed": i % 5 == 0, "invalid": False, "seeds_run": 5, "seeds_passed": i % 6},
                   "timing": {"decode_s": 1.0 + i % 7, "simulate_s": 2.0, "total_s": 3.0},
                   "generation": {"new_tokens": 100 + i}}
            store.write(c, rec, "<root/>")
        t0 = time.perf_counter()
        rep = build_report(tmp)
        dt = time.perf_counter() - t0
        print(f"report rebuild from {a.cells} cells: {dt:.2f} s ({1000 * dt / a.cells:.2f} ms a cell; "
              f"{len(json.dumps(rep)) // 1024} KiB of report.json)")


if __name__ == "__main__":
    main()
