"""Task definitions (a folder with task.json + palette.xml, named by ID or path; see taskdir) and the
world that simulates each. task.json is checked against schemas/task.schema.json when loaded."""
from __future__ import annotations

import importlib
from dataclasses import dataclass
from pathlib import Path

from ..taskdir import TaskError, read_task_json, task_dir, task_ids  # noqa: F401  (TaskError: re-exported)
from .taskschema import schema, validate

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
        return self.dir / "palette.xml"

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


def load_task(name: str) -> Task:
    """The task named by an ID (tasks/, TREEWRIGHT_TASKS, the editor's treewright.tasks) or by a folder
    path holding task.json. Its id is the folder's name. Raises TaskError with a message that says
    what is wrong: unknown task, task.json unreadable, not JSON, or not what the schema describes."""
    try:
        d = task_dir(name)
    except KeyError as e:
        raise TaskError(str(e.args[0])) from None
    spec = read_spec(d / "task.json", name)
    spec.setdefault("id", d.name)
    return Task(d.name, d, spec)


def read_spec(path: Path, name: str) -> dict:
    """task.json parsed and checked against the schema; TaskError 'task NAME: task.json: WHERE: WHAT'."""
    spec = read_task_json(path, name)
    try:
        sch = schema()
    except (OSError, ValueError):  # an installed copy without schemas/: load unchecked, as before
        sch = None
    problems = validate(spec, sch) if sch is not None else []
    if problems:
        where, what = problems[0]
        more = f" (and {len(problems) - 1} more problem{'s' if len(problems) > 2 else ''})" if len(problems) > 1 else ""
        raise TaskError(f"task {name}: task.json: {where or '(top level)'}: {what}{more}")
    return spec


def all_tasks() -> list[Task]:
    return [load_task(t) for t in task_ids()]
