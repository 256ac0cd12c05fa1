"""A project: several files whose trees one BehaviorTree.CPP factory registers together.

BT.CPP programs register several files or texts (``registerBehaviorTreeFromFile/Text``) and create a
tree by ID (``createTree("ID")``); Nav2's navigator loads every XML file in its
``bt_search_directories``. In such a set, a SubTree may call a tree of a sibling file, and a file with
several trees needs no ``main_tree_to_execute`` (the caller names the tree). A project is given by the
files checked together (the CLI's arguments, the editor's workspace), or by a ``treewright.toml`` in the
file's folder or above it::

    [project]
    search = ["behavior_trees", "../common_trees"]   # folders whose *.xml files are registered

Reading files never raises: a file that cannot be read is left out (its include-style problem is kept).
"""
from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass, field

from .document import read_included
from .files import read_regular
from .source import decode

TOML = "treewright.toml"
MAX_FILES = 512
MAX_LEVELS = 32


@dataclass
class Project:
    """Trees registered beside a file: tree ID -> the file that defines it, and the SubTrees each calls."""

    trees: dict[str, str] = field(default_factory=dict)
    calls: dict[str, tuple[str, ...]] = field(default_factory=dict)
    files: tuple[str, ...] = ()
    #: a caller may choose the tree to create (BT014 is information, not an error)
    caller_chooses: bool = True
    notes: list[str] = field(default_factory=list)

    @classmethod
    def from_files(cls, paths) -> "Project":
        p = cls()
        seen = []
        for path in list(paths)[:MAX_FILES]:
            full = os.path.realpath(path)
            if full in seen:
                continue
            seen.append(full)
            try:
                inc = read_included(full)
            except OSError as e:
                p.notes.append(f"{path}: {e.strerror or e}")
                continue
            for tid in inc.trees:
                p.trees.setdefault(tid, full)
            for tid, callees in inc.calls:
                if p.trees.get(tid) == full:
                    p.calls.setdefault(tid, callees)
        p.files = tuple(seen)
        return p

    def without(self, path: str | None) -> "Project":
        """The project as one of its files sees it: the trees of the other files."""
        if not path:
            return self
        full = os.path.realpath(path)
        trees = {t: f for t, f in self.trees.items() if f != full}
        calls = {t: c for t, c in self.calls.items() if t in trees}
        return Project(trees, calls, tuple(f for f in self.files if f != full), self.caller_chooses, list(self.notes))


def find_toml(path: str | None) -> str | None:
    """The nearest treewright.toml in the file's folder or above it."""
    if not path:
        return None
    d = os.path.dirname(os.path.realpath(path))
    for _ in range(MAX_LEVELS):
        cand = os.path.join(d, TOML)
        if os.path.isfile(cand):
            return cand
        up = os.path.dirname(d)
        if up == d:
            return None
        d = up
    return None


def search_folders(toml_path: str) -> tuple[list[str], list[str]]:
    """(folders, problems) named by a treewright.toml's [project] search list, relative to it."""
    try:
        data = tomllib.loads(decode(read_regular(toml_path)).text)
    except (OSError, tomllib.TOMLDecodeError, UnicodeError, ValueError) as e:
        return [], [f"{toml_path}: {e}"]
    search = (data.get("project") or {}).get("search", [])
    if isinstance(search, str):
        search = [search]
    if not isinstance(search, list) or not all(isinstance(s, str) for s in search):
        return [], [f"{toml_path}: [project] search must be a list of folder names"]
    base = os.path.dirname(toml_path)
    return [os.path.normpath(os.path.join(base, s)) for s in search], []


def files_in(folders: list[str]) -> list[str]:
    """The *.xml files directly in these folders, sorted (Project.from_files keeps those with trees)."""
    out = []
    for d in folders:
        try:
            names = sorted(os.listdir(d))
        except OSError:
            continue
        out.extend(os.path.join(d, n) for n in names if n.endswith(".xml") and os.path.isfile(os.path.join(d, n)))
    return out[:MAX_FILES]


def project_for(path: str | None) -> Project | None:
    """The project of a file's treewright.toml, as that file sees it; None without one."""
    toml = find_toml(path)
    if toml is None:
        return None
    folders, problems = search_folders(toml)
    p = Project.from_files(files_in(folders))
    p.notes.extend(problems)
    return p.without(path)
