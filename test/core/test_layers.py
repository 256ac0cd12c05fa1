"""The layers point one way (README, Architecture): bt <- check <- fix, and no module of those three imports a
module of the package inside a function to dodge a cycle."""
import ast
from pathlib import Path

import pytest

from core_helpers import REPO

PKG = REPO / "server" / "treewright"
UPPER = {"check", "fix", "sim", "gen", "ide", "lsp", "eval", "monitor", "lint", "cli"}
#: what each core layer must not import (its CLI front end, <layer>/command.py, is a front end: left out)
FORBIDDEN = {
    "bt": UPPER,
    "check": UPPER - {"check"},
    "fix": UPPER - {"check", "fix"},
}
#: imports inside a function that stay, with the reason
LOCAL_OK = {("bt/parse.py", "treewright.bt.scan"): "scan builds on parse's TagPos; parse falls back to it"}


def _imports(path: Path):
    """(module imported, inside a function?) for each import of a treewright module in the file."""
    rel = path.relative_to(PKG)
    here = ["treewright", *rel.parent.parts]
    tree = ast.parse(path.read_text(encoding="utf-8"))
    funcs = [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))]
    inner = {id(n) for f in funcs for n in ast.walk(f) if n is not f}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[:len(here) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            names = [mod] if node.module else [f"{mod}.{a.name}" for a in node.names]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:
            continue
        for m in names:
            if m == "treewright" or m.startswith("treewright."):
                yield m, id(node) in inner


def _files(layer):
    for p in sorted((PKG / layer).rglob("*.py")):
        if p.name != "command.py":
            yield p


@pytest.mark.parametrize("layer", sorted(FORBIDDEN))
def test_layer_imports_point_down(layer):
    bad = []
    for p in _files(layer):
        for mod, local in _imports(p):
            top = mod.split(".")[1] if "." in mod else ""
            if top in FORBIDDEN[layer]:
                bad.append(f"{p.relative_to(PKG)} imports {mod}")
            if local and (p.relative_to(PKG).as_posix(), mod) not in LOCAL_OK:
                bad.append(f"{p.relative_to(PKG)} imports {mod} inside a function")
    assert bad == []


def test_the_scan_sees_what_it_must_refuse(tmp_path):
    """_imports resolves relative imports and sees imports inside functions."""
    f = PKG / "check" / "__init__.py"
    mods = dict(_imports(f))
    assert "treewright.bt.document" in mods and mods["treewright.bt.document"] is False
    assert any(local for _, local in _imports(PKG / "lsp" / "longwork.py"))
