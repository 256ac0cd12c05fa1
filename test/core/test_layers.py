"""The layers point one way (README, Architecture), and no module imports a module of the package inside a
function to dodge an import cycle.

bt <- check <- fix; sim -> (bt, check); ide -> (bt, check, fix); gen -> (bt, check, fix, sim); eval -> gen;
lsp and cli (the front ends) on top; the modules at the top of the package (taskdir, cancel, atomic, errors,
extras, lifeline) are leaves any layer may use. A core package never imports treewright.cli or
treewright.lsp: it raises treewright.errors.UsageError or its own errors, and the front ends report them.
"""
import ast
from pathlib import Path

import pytest

from core_helpers import REPO

PKG = REPO / "server" / "treewright"
#: the packages under the front ends
CORE = {"bt", "check", "fix", "sim", "gen", "ide", "eval", "monitor", "lint"}
FRONT = {"lsp", "cli"}
#: the packages each package may import (besides itself and the leaves)
MAY_IMPORT = {
    "bt": set(),
    "check": {"bt"},
    "fix": {"bt", "check"},
    "sim": {"bt", "check"},
    "ide": {"bt", "check", "fix"},
    "lint": {"bt", "check"},
    "monitor": {"bt"},
    "gen": {"bt", "check", "fix", "sim"},
    "eval": {"bt", "check", "fix", "sim", "gen"},
    "lsp": CORE,
    "cli": CORE | {"lsp"},
}

#: imports of a treewright module inside a function that stay, each with its reason: a lazy import of what
#: is costly to load where it is not needed. None dodges a cycle: a shared piece goes down a layer instead
#: (bt/tags.py holds the records bt/parse.py and bt/scan.py both make). A new entry needs a reason of that
#: kind; an import that would cycle is a sign that something sits in the wrong layer.
LOCAL_IMPORTS = {
    # the front ends load a command's machinery when that command runs, not for every command
    # (`treewright check` in a pre-commit hook must not pay for the simulator, pygls or the trainer)
    ("cli/lsp.py", "treewright.lsp.handlers"): "pygls and the server (about 0.7 s) for `serve` only",
    ("cli/lsp.py", "treewright.lsp.hygiene"): "pygls and the server for `serve` only",
    ("cli/lsp.py", "treewright.lsp.jobs"): "the server's worker pool for `serve` only",
    ("cli/sim.py", "treewright.sim.api"): "the simulator (engine, worlds, report) for `simulate` only",
    ("cli/eval.py", "treewright.eval.runner"): "the evaluation harness (it imports the simulator) for `eval` only",
    ("cli/eval.py", "treewright.eval.report"): "the evaluation report for `eval` only",
    ("cli/eval.py", "treewright.eval.cells"): "the evaluation's cells for `eval` only",
    ("cli/eval.py", "treewright.eval.openset"): "the open-set evaluation for `eval --descriptions` only",
    ("cli/gen.py", "treewright.gen.data"): "the training data's readers and builders for `train` only",
    ("cli/gen.py", "treewright.gen.train"): "the trainer for `train` only",
    ("cli/monitor.py", "treewright.monitor.live"): "the Groot2 client (ZeroMQ) for `monitor` only",
    # the simulator is an optional extra (PyBullet): generation runs without it and says so
    ("gen/api.py", "treewright.sim.api"): "the simulator (optional extra) for a task's search and repair only",
    ("gen/dataengine.py", "treewright.sim.api"): "the simulator (optional extra) for verified data and repair pairs only",
}
GEN_TO_MOVE: set = set()  # gen/'s function-level imports have all moved to the top of their modules


def _module_exists(name: str) -> bool:
    rel = Path(*name.split(".")[1:])
    return (PKG / rel).with_suffix(".py").is_file() or (PKG / rel / "__init__.py").is_file()


def _imports(path: Path):
    """(module imported, inside a function?) for each import of a treewright module in the file; `from X import
    y` names X.y where that is a module."""
    rel = path.relative_to(PKG)
    here = ["treewright", *rel.parent.parts]
    tree = ast.parse(path.read_text(encoding="utf-8"))
    funcs = [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))]
    inner = {id(n) for f in funcs for n in ast.walk(f) if n is not f}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[:len(here) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            subs = [f"{mod}.{a.name}" for a in node.names]
            names = [s if s.startswith("treewright.") and _module_exists(s) else mod for s in subs]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:
            continue
        for m in dict.fromkeys(names):
            if m == "treewright" or m.startswith("treewright."):
                yield m, id(node) in inner


def _files(where: str = ""):
    return sorted((PKG / where).rglob("*.py"))


def _rel(p: Path) -> str:
    return p.relative_to(PKG).as_posix()


def _package_of(mod: str) -> str | None:
    """The package of treewright a module is in (bt, check, ..., cli), or None for a leaf (treewright.atomic,
    treewright.taskdir, the data paths of treewright/__init__)."""
    parts = mod.split(".")
    return parts[1] if len(parts) > 1 and (PKG / parts[1] / "__init__.py").is_file() else None


def test_every_package_has_a_layer():
    packages = {p.parent.name for p in PKG.glob("*/__init__.py")}
    assert packages == set(MAY_IMPORT)


@pytest.mark.parametrize("layer", sorted(CORE))
def test_the_core_imports_no_front_end(layer):
    """No core module imports treewright.cli or treewright.lsp, at the top or inside a function."""
    bad = [f"{_rel(p)} imports {mod}" for p in _files(layer) for mod, _ in _imports(p) if _package_of(mod) in FRONT]
    assert bad == []


@pytest.mark.parametrize("layer", sorted(MAY_IMPORT))
def test_layer_imports_point_down(layer):
    allowed = MAY_IMPORT[layer] | {layer}
    bad = [f"{_rel(p)} imports {mod}" for p in _files(layer) for mod, _ in _imports(p)
           if _package_of(mod) is not None and _package_of(mod) not in allowed]
    assert bad == []


def test_the_leaves_import_no_package():
    """taskdir, cancel, atomic, errors, extras, lifeline: usable by every layer, so they import none."""
    bad = [f"{_rel(p)} imports {mod}" for p in PKG.glob("*.py") if p.name != "__main__.py"
           for mod, _ in _imports(p) if _package_of(mod) is not None]
    assert bad == []


def test_imports_inside_functions_are_listed():
    """An import of a treewright module inside a function is in LOCAL_IMPORTS (with its reason) or, in gen/,
    in GEN_TO_MOVE; anything else belongs at the top of the module, or, where that would cycle, the shared
    piece belongs a layer down."""
    bad = [f"{_rel(p)} imports {mod} inside a function" for p in _files() for mod, local in _imports(p)
           if local and (_rel(p), mod) not in LOCAL_IMPORTS and (_rel(p), mod) not in GEN_TO_MOVE]
    assert bad == []


def test_the_list_has_no_stale_entry():
    found = {(_rel(p), mod) for p in _files() for mod, local in _imports(p) if local}
    assert sorted(set(LOCAL_IMPORTS) - found) == []
    assert all(f.startswith("gen/") for f, _ in GEN_TO_MOVE)


def test_the_scan_sees_what_it_must_refuse():
    """_imports resolves relative imports, names the module of `from package import module`, and sees imports
    inside functions."""
    mods = dict(_imports(PKG / "check" / "__init__.py"))
    assert "treewright.bt.document" in mods and mods["treewright.bt.document"] is False
    local = dict(_imports(PKG / "cli" / "sim.py"))
    assert local["treewright.sim.api"] is True and local["treewright.errors"] is False
    assert dict(_imports(PKG / "lsp" / "longwork.py"))["treewright.gen.api"] is False  # from ..gen import api
    assert _package_of("treewright.atomic") is None and _package_of("treewright.SCHEMAS") is None
    assert _package_of("treewright.cli.check") == "cli"
