"""Where task definitions live: tasks/<id>/ (palette.xml, task.json, ...)."""
from __future__ import annotations

from pathlib import Path

from . import TASKS


def task_ids() -> list[str]:
    return sorted(p.name for p in TASKS.iterdir() if (p / "task.json").is_file()) if TASKS.is_dir() else []


def task_dir(task_id: str) -> Path:
    d = TASKS / task_id
    if not (d / "task.json").is_file():
        known = ", ".join(task_ids()) or "none"
        raise KeyError(f"unknown task {task_id!r} (known: {known})")
    return d


def task_palette(task_id: str) -> Path:
    return task_dir(task_id) / "palette.xml"
