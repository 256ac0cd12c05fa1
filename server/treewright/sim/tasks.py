"""Task definitions (tasks/<id>/task.json + palette.xml) and the world that simulates each."""
from __future__ import annotations

import importlib
import json
from dataclasses import dataclass
from pathlib import Path

from ..taskdir import task_dir, task_ids, task_palette

#: task.json "world.kind" -> World class
WORLD_KINDS = {
    "navigation": "treewright.sim.worlds.navigation:NavigationWorld",
    "mobile_manipulator": "treewright.sim.worlds.mobile_arm:NavArmWorld",
    "exploration": "treewright.sim.worlds.exploration:ExplorationWorld",
    "arm_search": "treewright.sim.worlds.manipulation:ArmSearchWorld",
    "active_vision": "treewright.sim.worlds.manipulation:ActiveVisionWorld",
    "buttons": "treewright.sim.worlds.manipulation:ButtonsWorld",
    "assembly": "treewright.sim.worlds.assembly:AssemblyWorld",
}


class TaskError(Exception):
    """Unknown task or a task definition that cannot be used."""


@dataclass
class Task:
    id: str
    dir: Path
    spec: dict

    @property
    def seeds(self) -> list[int]:
        return [int(s) for s in self.spec.get("seeds", [1, 2, 3, 4, 5])]

    @property
    def time_budget_s(self) -> float:
        return float(self.spec.get("time_budget_s", 120.0))

    @property
    def palette_path(self) -> Path:
        return task_palette(self.id)

    @property
    def name(self) -> str:
        return self.spec.get("name", self.id)

    def world_class(self):
        kind = self.spec.get("world", {}).get("kind")
        target = WORLD_KINDS.get(kind)
        if target is None:
            raise TaskError(f"task {self.id}: unknown world kind {kind!r} (known: {', '.join(sorted(WORLD_KINDS))})")
        mod, cls = target.split(":")
        return getattr(importlib.import_module(mod), cls)

    def make_world(self, seed: int):
        return self.world_class()(self.spec, seed)


def load_task(task_id: str) -> Task:
    try:
        d = task_dir(task_id)
    except KeyError as e:
        raise TaskError(str(e.args[0])) from None
    try:
        spec = json.loads((d / "task.json").read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise TaskError(f"task {task_id}: cannot read task.json: {e}") from None
    spec.setdefault("id", task_id)
    return Task(task_id, d, spec)


def all_tasks() -> list[Task]:
    return [load_task(t) for t in task_ids()]
