"""Where task definitions live: a folder holding task.json (and palette.xml, reference.xml, ...).

A task is named either by an ID or by a folder path:

- an ID (a folder name, without '/' or '..') is looked up in the search path: the repository's
  tasks/ first, then each folder of the environment variable TREEWRIGHT_TASKS (os.pathsep-separated),
  then the folders given to set_search_path (the editor's treewright.tasks setting); the first
  <folder>/<id>/task.json wins;
- anything else (or an ID found nowhere) is a folder path, absolute or relative to the current
  directory, that must hold task.json. Its ID is the folder's name.

This module is the one place that finds a task, reads its task.json (read_task_json, task_spec; the
simulator adds its schema check) and knows the task comment; every front end (cli, lsp, gen, sim, eval)
goes through it. Palettes are loaded by treewright.bt.palette.resolve.
"""
from __future__ import annotations

import json
import os
import re
from pathlib import Path

from . import TASKS

#: environment variable: more folders of tasks (each holding <id>/task.json), os.pathsep-separated
ENV = "TREEWRIGHT_TASKS"

_extra: list[Path] = []


class TaskNotFound(KeyError):
    """No task by that name; str() is the message (a plain KeyError would quote it)."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class TaskError(Exception):
    """Unknown task or a task definition that cannot be used."""


def set_search_path(folders) -> None:
    """More folders of tasks, searched after tasks/ and TREEWRIGHT_TASKS (the language server's
    treewright.tasks setting). Relative folders are taken relative to the current directory; give
    absolute ones where that matters. None or [] clears them."""
    _extra[:] = [Path(os.path.expanduser(str(f))) for f in (folders or []) if str(f).strip()]


def search_path() -> list[Path]:
    """The folders an ID is looked up in, in order (folders that do not exist included)."""
    env = [Path(os.path.expanduser(f)) for f in os.environ.get(ENV, "").split(os.pathsep) if f.strip()]
    out: list[Path] = []
    for f in [TASKS, *env, *_extra]:
        if f not in out:
            out.append(f)
    return out


def _ids_in(folder: Path) -> list[str]:
    try:
        return [p.name for p in folder.iterdir() if (p / "task.json").is_file()]
    except OSError:
        return []


def task_ids() -> list[str]:
    """Every ID the search path holds (tasks/ and the extra folders), sorted."""
    return sorted({i for f in search_path() for i in _ids_in(f)})


#: the comment a tree file names its task with: <!-- treewright-task: t1-navigation -->
TASK_COMMENT = re.compile(r"<!--\s*treewright-task\s*:\s*([A-Za-z0-9_.\-]+)\s*-->")


def task_from_text(text: str) -> str | None:
    """The task a file's first ``<!-- treewright-task: ID -->`` comment names, or None. The name is
    returned as written (callers refuse one that is not an ID: a file never names a path)."""
    m = TASK_COMMENT.search(text)
    return m.group(1) if m else None


def is_id(name: str) -> bool:
    """Whether name has the shape of an ID (a single folder name) rather than of a path."""
    seps = [s for s in (os.sep, os.altsep, "/") if s]
    return bool(name) and name not in (".", "..") and not any(s in name for s in seps) \
        and not name.startswith("~") and not os.path.isabs(name)


def _as_folder(name: str) -> Path | None:
    p = Path(os.path.expanduser(name))
    if p.name == "task.json" and p.is_file():
        p = p.parent
    return p.resolve() if (p / "task.json").is_file() else None


def task_dir(name: str) -> Path:
    """The folder of the task named by an ID or a folder path. Raises TaskNotFound (a KeyError)."""
    name = str(name).strip()
    if is_id(name):
        for f in search_path():
            d = f / name
            if (d / "task.json").is_file():
                return d
    found = _as_folder(name) if name else None
    if found is not None:
        return found
    known = ", ".join(task_ids()) or "none"
    hint = f"a task is an ID (known: {known}) or a folder path holding task.json"
    extra = [str(f) for f in search_path()[1:]]
    where = f"; IDs are looked up in {TASKS}" + "".join(f", {f}" for f in extra) if extra else ""
    if not name:
        raise TaskNotFound(f"no task named: {hint}")
    if is_id(name):
        raise TaskNotFound(f"unknown task {name!r}: {hint}{where}")
    p = Path(os.path.expanduser(name))
    if ".." in p.parts and not p.is_dir():
        why = (f"{name!r} is not a task ID (an ID is a folder name, without '/' or '..') "
               f"and not a folder holding task.json")
    elif p.is_dir():
        why = f"the folder {name!r} holds no task.json"
    else:
        why = f"no folder {name!r}"
    raise TaskNotFound(f"unknown task {name!r}: {why}; {hint}")


def task_id(name: str) -> str:
    """The ID of the task named by an ID or a path: its folder's name."""
    return task_dir(name).name


def task_palette(name: str) -> Path:
    return task_dir(name) / "palette.xml"


def read_task_json(path: Path, name: str) -> dict:
    """A task.json parsed (not checked against the schema: treewright.sim.tasks does that). Raises TaskError
    'task NAME: task.json: WHAT' when it cannot be read or is not JSON."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise TaskError(f"task {name}: task.json: cannot read {path}: {getattr(e, 'strerror', None) or e}") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise TaskError(f"task {name}: task.json: line {e.lineno}, column {e.colno}: not valid JSON: {e.msg}") from None


def task_spec(name: str) -> tuple[Path, dict]:
    """(folder, parsed task.json) of the task named by an ID or a folder path. Raises TaskNotFound (a
    KeyError) or TaskError."""
    d = task_dir(name)
    return d, read_task_json(d / "task.json", name)
