"""The server's settings (``treewright.*``): checked once when they arrive, and the palette globs
expanded once (on a settings change or a file event), within bounds.

A wrong-typed setting (``"treewright.palettes": 5``) is dropped with a message saying so; it never
reaches the code that checks documents. Expanding ``treewright.palettes`` walks the file system: a glob
such as ``/usr/**/*.xml`` is stopped after :data:`GLOB_SECONDS` or :data:`MAX_PALETTE_FILES` files, and
the note says which bound was hit.
"""
from __future__ import annotations

import fnmatch
import glob
import math
import os
import re
import time
from typing import Any

from ..bt import version as BTV

#: the most palette files one workspace folder's treewright.palettes may name
MAX_PALETTE_FILES = 256
#: the longest one expansion of treewright.palettes may walk the file system
GLOB_SECONDS = 2.0
#: the most bytes of palette files loaded for one document (each file is also capped at 20 MB)
MAX_PALETTE_BYTES = 64 * 2 ** 20

#: minutes a loaded generation model stays in memory without a request (treewright.modelIdleMinutes)
DEFAULT_MODEL_IDLE_MIN = 30.0

_LISTS = ("palettes", "tasks")
_STRINGS = ("model", "python")
_NUMBERS = ("generateTimeout", "simulateTimeout")


def _type_name(v: Any) -> str:
    return {bool: "a boolean", int: "a number", float: "a number", str: "a string", list: "a list", dict: "an object",
            type(None): "null"}.get(type(v), type(v).__name__)


def check_settings(raw: Any) -> tuple[dict, list[str]]:
    """(usable settings, problems): wrong-typed values are left out (their defaults apply) and named."""
    if raw is None:
        return {}, []
    if not isinstance(raw, dict):
        return {}, [f"The treewright settings must be an object, not {_type_name(raw)}: they are ignored."]
    out, problems = dict(raw), []
    for name in _LISTS:
        v = raw.get(name)
        if v is None:
            continue
        if isinstance(v, str):
            v = [v]
        if not isinstance(v, list):
            problems.append(f"treewright.{name} must be a list of strings (globs or folders), not {_type_name(v)} "
                            f"({json_text(v)}): it is ignored.")
            out.pop(name)
            continue
        bad = [x for x in v if not isinstance(x, str)]
        if bad:
            problems.append(f"treewright.{name} must hold strings only; {json_text(bad[0])} ({_type_name(bad[0])}) "
                            "is ignored.")
        out[name] = [x for x in v if isinstance(x, str) and x.strip()]
    for name in _STRINGS:
        v = raw.get(name)
        if v is not None and not isinstance(v, str):
            problems.append(f"treewright.{name} must be a string, not {_type_name(v)}: it is ignored.")
            out.pop(name)
    for name in _NUMBERS:
        v = raw.get(name)
        if v is None or v == "":
            continue
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            problems.append(f"treewright.{name} must be a positive number of seconds, not {json_text(v)}: "
                            "the default is used.")
            out.pop(name)
    v = raw.get("modelIdleMinutes")
    if v is not None and (isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0):
        problems.append(f"treewright.modelIdleMinutes must be a number of minutes, 0 or more (0: keep the model "
                        f"loaded), not {json_text(v)}: the default ({DEFAULT_MODEL_IDLE_MIN:g}) is used.")
        out.pop("modelIdleMinutes")
    v = raw.get("btcppVersion")
    if v is not None and v != "":
        try:
            BTV.parse(v if isinstance(v, str) else None if v is None else str(v))
            if not isinstance(v, str):
                raise ValueError(f"treewright.btcppVersion must be a string such as \"4.10\", not {_type_name(v)}")
        except ValueError as e:
            problems.append(f"{e}: the default ({BTV.label(BTV.DEFAULT)}) is used.")
            out.pop("btcppVersion")
    v = raw.get("generateOptions")
    if v is not None and not isinstance(v, dict):
        problems.append(f"treewright.generateOptions must be an object, not {_type_name(v)}: it is ignored.")
        out.pop("generateOptions")
    v = raw.get("simulationSeeds")
    if v is not None and not (isinstance(v, list) and all(isinstance(x, int) and not isinstance(x, bool) for x in v)):
        problems.append(f"treewright.simulationSeeds must be a list of integers, not {json_text(v)}: "
                        "the task's own seeds are used.")
        out.pop("simulationSeeds")
    return out, problems


def json_text(v: Any, limit: int = 60) -> str:
    import json

    try:
        s = json.dumps(v)
    except (TypeError, ValueError):
        s = repr(v)
    return s if len(s) <= limit else s[:limit - 3] + "..."


# ---- bounded glob expansion ------------------------------------------------------------------------

class _Stop(Exception):
    pass


def _split(pattern: str) -> tuple[str, list[str]]:
    """The longest leading folder without wildcards, and the remaining path components."""
    parts = pattern.replace(os.sep, "/").split("/")
    fixed: list[str] = []
    for k, p in enumerate(parts):
        if glob.has_magic(p):
            root = "/".join(fixed) or ("/" if pattern.startswith("/") else ".")
            if pattern.startswith("/") and not root.startswith("/"):
                root = "/" + root
            return root, [x for x in parts[k:] if x != ""]
        fixed.append(p)
    return pattern, []


def _hidden(name: str) -> bool:
    return name.startswith(".")


def _walk(root: str, parts: list[str], deadline: float, out: list[str], seen: set[str], limit: int) -> None:
    """Files matching parts under root, like glob(recursive=True): '**' matches any number of folders,
    hidden names only match a component that starts with '.'; '**' follows links to folders, each real
    folder once (no loops)."""
    regex = [None if p == "**" else re.compile(fnmatch.translate(p)) for p in parts]
    stack = [(root, 0)]
    walked: set[tuple[str, int]] = set()  # (real folder, component) pairs seen under '**'
    while stack:
        if time.monotonic() >= deadline:
            raise _Stop("time")
        d, i = stack.pop()
        if i == len(parts):
            if d not in seen and os.path.isfile(d):  # palettes are files: folders a glob meets are skipped
                if len(out) >= limit:
                    raise _Stop("count")
                seen.add(d)
                out.append(d)
            continue
        part = parts[i]
        if part == "**":
            real = (os.path.realpath(d), i)
            if real in walked:
                continue
            walked.add(real)
            nxt = [(d, i + 1)]
            try:
                with os.scandir(d) as it:
                    entries = sorted(it, key=lambda e: e.name)
            except OSError:
                entries = []
            last = i + 1 == len(parts)
            for e in entries:
                if _hidden(e.name):
                    continue
                try:
                    if e.is_dir():
                        nxt.append((e.path, i))
                    elif last:
                        nxt.append((e.path, i + 1))
                except OSError:
                    pass
            stack.extend(reversed(nxt))
            continue
        if not glob.has_magic(part):
            p = os.path.join(d, part)
            if os.path.lexists(p):
                stack.append((p, i + 1))
            continue
        try:
            with os.scandir(d) as it:
                names = sorted(e.name for e in it)
        except OSError:
            continue
        rx = regex[i]
        hits = [n for n in names if rx.match(n) and (part.startswith(".") or not _hidden(n))]
        stack.extend((os.path.join(d, n), i + 1) for n in reversed(hits))


def expand_palette_globs(globs: list[str], base: str, max_files: int = MAX_PALETTE_FILES,
                         seconds: float = GLOB_SECONDS) -> tuple[list[str], list[str]]:
    """(files, notes): the files treewright.palettes names for a workspace folder, in order, without
    duplicates. A plain path is kept even when it does not exist (loading it says so). Stops after
    `seconds` or `max_files` files; notes say so."""
    deadline = time.monotonic() + seconds
    files: list[str] = []
    seen: set[str] = set()
    notes: list[str] = []
    for g in globs:
        if not isinstance(g, str) or not g.strip():
            continue
        expanded = os.path.expanduser(g)
        pattern = expanded if os.path.isabs(expanded) else os.path.join(base, g)
        if not glob.has_magic(pattern):
            if pattern in seen:
                continue
            if len(files) >= max_files:
                notes.append(f"treewright.palettes names more than {max_files} files: only the first {max_files} "
                             "are loaded.")
                break
            seen.add(pattern)
            files.append(pattern)
            continue
        root, parts = _split(pattern)
        try:
            _walk(root, parts, deadline, files, seen, max_files)
        except _Stop as stop:
            if stop.args[0] == "time":
                notes.append(f"treewright.palettes: expanding {g!r} took longer than {seconds:g} s, so it was "
                             f"stopped ({len(files)} files found until then); use a narrower pattern.")
            else:
                notes.append(f"treewright.palettes names more than {max_files} files (at {g!r}): only the first "
                             f"{max_files} are loaded; use a narrower pattern.")
            break
    return files, notes


def btcpp_version(settings: dict) -> tuple[int, int, int]:
    """The BehaviorTree.CPP release treewright.btcppVersion names (checked by check_settings), or the default."""
    try:
        return BTV.parse(settings.get("btcppVersion"))
    except ValueError:
        return BTV.DEFAULT
