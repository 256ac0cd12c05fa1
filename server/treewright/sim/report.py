"""Simulation results and the report directory: report.json, a top-down path plot per seed and a
camera snapshot per seed (path.png / camera.png are the headline seed's: the first that failed,
else the first)."""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from ..atomic import copy_file, open_for_write, write_text


@dataclass
class SeedResult:
    seed: int
    passed: bool
    reason: str
    checks: list[str]
    status: str  # the tree's final status (RUNNING when stopped at the time budget)
    timed_out: bool
    sim_time: float
    wall_time: float
    ticks: int
    scenario: dict
    trace: list[dict] = field(default_factory=list)
    trace_omitted: int = 0  # trace events left out of the middle of a very long run
    events: list[dict] = field(default_factory=list)
    final_state: dict = field(default_factory=dict)
    failed_nodes: list[dict] = field(default_factory=list)
    path: list = field(default_factory=list)
    images: dict = field(default_factory=dict)
    error: str | None = None
    #: a wrong order's hint (rules.Verdict.order): the executor paths of the leaf that must act first and
    #: of the one that acted before it
    order: dict | None = None
    #: a job done but not ended (rules.Verdict.surplus): the leaves that acted only after it was complete
    surplus: dict | None = None

    @property
    def real_time_factor(self) -> float:
        return self.sim_time / self.wall_time if self.wall_time > 0 else 0.0

    def to_dict(self) -> dict:
        return {
            "seed": self.seed, "verdict": "pass" if self.passed else "fail", "passed": self.passed,
            "reason": self.reason, "checks": self.checks, "tree_status": self.status, "timed_out": self.timed_out,
            "sim_time_s": round(self.sim_time, 3), "wall_time_s": round(self.wall_time, 3),
            "real_time_factor": round(self.real_time_factor, 1), "ticks": self.ticks, "scenario": self.scenario,
            "error": self.error, "failed_nodes": self.failed_nodes, "final_state": self.final_state,
            "trace": self.trace, "trace_omitted": self.trace_omitted, "events": self.events, "path": self.path, "images": self.images,
            "order": self.order, "surplus": self.surplus,
        }


@dataclass
class SimulationReport:
    task_id: str
    task_name: str
    passed: bool
    seeds: list[SeedResult]
    time_budget_s: float
    diagnostics: list[dict] = field(default_factory=list)  # validator errors when the tree is invalid
    invalid: bool = False
    report_dir: str | None = None

    @property
    def reason(self) -> str:
        if self.invalid:
            n = len(self.diagnostics)
            first = self.diagnostics[0] if self.diagnostics else {}
            return (f"the tree is invalid for task {self.task_id} ({n} error{'s' if n != 1 else ''}; first: line "
                    f"{first.get('line')}: {first.get('message')})")
        bad = [s for s in self.seeds if not s.passed]
        if not bad:
            if len(self.seeds) == 1:
                return f"passed under seed {self.seeds[0].seed}"
            return f"passed under all {len(self.seeds)} seeds"
        return f"failed under {len(bad)} of {len(self.seeds)} seeds; seed {bad[0].seed}: {bad[0].reason}"

    @property
    def failed_nodes(self) -> list[dict]:
        """Leaves that failed in the seeds that failed: {line, node, reason, seed} (editor diagnostics)."""
        out = []
        for s in self.seeds:
            if not s.passed:
                out.extend({**f, "seed": s.seed} for f in s.failed_nodes)
        return out

    def to_dict(self) -> dict:
        return {
            "task": self.task_id, "task_name": self.task_name,
            "verdict": "pass" if self.passed else "fail", "passed": self.passed, "reason": self.reason,
            "invalid": self.invalid, "diagnostics": self.diagnostics, "time_budget_s": self.time_budget_s,
            "seeds": [s.to_dict() for s in self.seeds], "failed_nodes": self.failed_nodes,
            "report_dir": self.report_dir,
        }

    def summary_lines(self) -> list[str]:
        lines = [f"{self.task_id}: {'PASS' if self.passed else 'FAIL'} - {self.reason}"]
        for s in self.seeds:
            lines.append(f"  seed {s.seed}: {'pass' if s.passed else 'FAIL'} ({s.status}, {s.sim_time:.1f} s simulated"
                         f" in {s.wall_time:.2f} s) {s.reason}")
        return lines


def plot_path(world, path: Path, title: str) -> None:
    """Top-down plot: obstacles/stations, task waypoints, the robot's path (matplotlib Agg)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure
    from matplotlib.patches import Rectangle

    fig = Figure(figsize=(5.5, 6.0), dpi=90)
    ax = fig.add_subplot(111)
    colours = {"wall": "#888899", "obstacle": "#a07850", "blocker": "#d9362b", "station": "#4a7bd0",
               "object": "#2c9c4a", "button": "#c9a000", "tray": "#7a4ab0"}
    for o in world.obstacles:
        ax.add_patch(Rectangle((o.x - o.hx, o.y - o.hy), 2 * o.hx, 2 * o.hy, color=colours.get(o.kind, "#999999"),
                               alpha=0.8 if o.kind != "wall" else 0.5))
        if o.kind not in ("wall",):
            ax.annotate(o.name, (o.x, o.y), fontsize=6, ha="center", va="center")
    for name, x, y in world.waypoints:
        ax.plot([x], [y], marker="*", color="#e08000", markersize=12)
        ax.annotate(name, (x, y), textcoords="offset points", xytext=(6, 6), fontsize=7)
    if world.path:
        xs = [p[1] for p in world.path]
        ys = [p[2] for p in world.path]
        ax.plot(xs, ys, "-", color="#1f5fbf", linewidth=1.5, label=world.path_label)
        ax.plot(xs[:1], ys[:1], "o", color="#1f5fbf")
        ax.plot(xs[-1:], ys[-1:], "s", color="#1f5fbf")
        ax.legend(loc="lower right", fontsize=7)
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, fontsize=9)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    with open_for_write(path) as fh:
        fig.savefig(fh, format="png")


def write_report(report: SimulationReport, directory: Path, headline_images: dict[str, Path] | None = None) -> Path:
    """report.json (and the headline images) in directory, each written atomically (treewright.atomic)."""
    directory.mkdir(parents=True, exist_ok=True)
    if headline_images:
        for name, src in headline_images.items():
            if src and Path(src).is_file():
                copy_file(src, directory / name)
    report.report_dir = str(directory)
    out = directory / "report.json"
    write_text(out, json.dumps(report.to_dict(), indent=1))
    return out
