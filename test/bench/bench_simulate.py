"""Simulation speed: every task's reference solution under the task's whole seed set.

    .venv/bin/python test/bench/bench_simulate.py [--jobs 2] [--task ID ...]

Per task: seeds, simulated seconds, wall seconds, real-time factor (simulated / wall), and the
baseline measured in the same process: the same world (same seeds) stepped for the same simulated
time with no tree and no skills, i.e. bare physics. "overhead" = wall / bare-physics wall (what the
tree, the skills, IK, planning and cameras cost on top of stepping). Total wall time for all nine
(target: under 60 s on 2 cores; --jobs 2 runs tasks in two processes). No report images are written.
"""
from __future__ import annotations

import argparse
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "server"))

from treewright.sim.api import simulate  # noqa: E402
from treewright.sim.tasks import load_task  # noqa: E402
from treewright.taskdir import task_ids  # noqa: E402


def bench_task(task_id: str) -> dict:
    task = load_task(task_id)
    text = (task.dir / "reference.xml").read_text()
    t0 = time.perf_counter()
    rep = simulate(text, task_id)
    wall = time.perf_counter() - t0
    sim = sum(s.sim_time for s in rep.seeds)
    # baseline: bare physics of the same worlds for the same simulated time
    t1 = time.perf_counter()
    build = 0.0
    for s in rep.seeds:
        tb = time.perf_counter()
        w = task.make_world(s.seed)
        build += time.perf_counter() - tb
        n = max(1, int(round(s.sim_time / 0.1)))
        for _ in range(n):
            w.step(0.1)
        w.close()
    bare = time.perf_counter() - t1
    return {"task": task_id, "passed": rep.passed, "seeds": len(rep.seeds), "sim": sim, "wall": wall, "bare": bare,
            "build": build}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=1, help="tasks simulated in parallel processes (default 1)")
    ap.add_argument("--task", action="append", help="only these tasks")
    args = ap.parse_args()
    ids = args.task or task_ids()
    t0 = time.perf_counter()
    if args.jobs > 1:
        with ProcessPoolExecutor(args.jobs) as pool:
            rows = list(pool.map(bench_task, ids))
    else:
        rows = [bench_task(t) for t in ids]
    total_wall = time.perf_counter() - t0
    print(f"{'task':28} {'ok':>4} {'seeds':>5} {'sim s':>7} {'wall s':>7} {'RTF':>6} {'bare RTF':>8} {'overhead':>8}")
    for r in rows:
        print(f"{r['task']:28} {'yes' if r['passed'] else 'NO':>4} {r['seeds']:>5} {r['sim']:7.1f} {r['wall']:7.2f} "
              f"{r['sim'] / r['wall']:6.1f} {r['sim'] / r['bare']:8.1f} {r['wall'] / r['bare']:7.2f}x")
    sim = sum(r["sim"] for r in rows)
    wall = sum(r["wall"] for r in rows)
    bare = sum(r["bare"] for r in rows)
    print(f"{'all':28} {'yes' if all(r['passed'] for r in rows) else 'NO':>4} {sum(r['seeds'] for r in rows):>5} "
          f"{sim:7.1f} {wall:7.2f} {sim / wall:6.1f} {sim / bare:8.1f} {wall / bare:7.2f}x")
    print(f"wall time to simulate all {len(rows)} reference solutions (all seeds, no images): "
          f"{wall:.1f} s summed over tasks; {total_wall:.1f} s elapsed including baselines with --jobs {args.jobs}")
    return 0 if all(r["passed"] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
