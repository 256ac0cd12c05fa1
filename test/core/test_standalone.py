"""The repository stands on its own: a fresh clone has no reference folder beside it (that exists only
on developers' machines), so nothing in server/, test/ or scripts/ may point there, and the outside data
the tests and the training recipe use ships in the repo, each folder with its SOURCE.md and LICENSE."""
import re
from pathlib import Path

import pytest

from core_helpers import REPO

THIS = Path(__file__).resolve()
SCANNED = ["server", "test", "scripts"]
SKIP_DIRS = {"__pycache__", "node_modules", ".pytest_cache", ".hypothesis"}
# the reference folder's name, written in pieces so that this file does not name the path itself
REF = "sha" + "red"
# "<parent>/REF", or a path built from the repository's parent: ROOT.parent / REF, parents[3] / REF
PATTERNS = [re.compile(r"\.\./" + REF), re.compile(r"""\.parents?(\[\d+\])?\s*/\s*["']""" + REF + r"\b")]
# Files that only name the reference folder as where a figure was copied from by hand (never read at run time) and
# that belong to another part of the project; reword them and drop them from here.
KNOWN: dict[str, str] = {}  # files allowed to name the reference folder (none)
DATA_FOLDERS = [REPO / "test" / "data", REPO / "models" / "data"]


def _text_files():
    for top in SCANNED:
        for p in sorted((REPO / top).rglob("*")):
            if not p.is_file() or SKIP_DIRS & set(p.relative_to(REPO).parts) or p.resolve() == THIS:
                continue
            raw = p.read_bytes()
            if b"\0" in raw[:8192]:  # binary (zip, safetensors, png)
                continue
            yield p, raw.decode("utf-8", "replace")


def test_nothing_points_at_the_shared_folder():
    hits = []
    for p, text in _text_files():
        rel = p.relative_to(REPO).as_posix()
        if rel in KNOWN:
            continue
        for n, line in enumerate(text.splitlines(), 1):
            if any(pat.search(line) for pat in PATTERNS):
                hits.append(f"{rel}:{n}: {line.strip()[:120]}")
    assert hits == [], "paths into the reference folder (use the in-repo copies under test/data or models/data):\n" + "\n".join(hits)


def test_the_scan_sees_what_it_must_reject():
    assert any(p.match("*.py") for p, _ in _text_files())
    for bad in [f'X = ROOT.parent / "{REF}" / "data"', f"glob('../{REF}/data/nav2/*.xml')",
                f'Path(__file__).resolve().parents[3] / "{REF}"']:
        assert any(pat.search(bad) for pat in PATTERNS), bad
    assert not any(pat.search('"__shared_blackboard"') or pat.search("std::shared_ptr<T>") for pat in PATTERNS)


@pytest.mark.parametrize("folder", [p for top in DATA_FOLDERS for p in sorted(top.iterdir()) if p.is_dir()],
                         ids=lambda p: p.relative_to(REPO).as_posix())
def test_each_copied_data_folder_has_source_and_licence(folder):
    for name in ("SOURCE.md", "LICENSE"):
        f = folder / name
        assert f.is_file() and f.stat().st_size > 100, f"{folder.relative_to(REPO)} needs {name}"
    source = (folder / "SOURCE.md").read_text().lower()
    # where it came from: copied by hand from the reference folder, or rebuilt by a script kept beside it
    assert "copied from the project's reference folder" in source or (
        "extracted by `extract.py`" in source and (folder / "extract.py").is_file()), folder


def test_the_expected_copies_are_there():
    names = {p.relative_to(REPO).as_posix() for top in DATA_FOLDERS for p in top.iterdir() if p.is_dir()}
    assert {"test/data/nav2", "test/data/ghzouli", "models/data/btgenbot"} <= names


def test_the_training_recipe_reads_in_repo_copies():
    from treewright.gen import data as D

    for f in (D.BTGENBOT_SET, D.EVAL_PROMPTS, D.NAV2_PALETTE):
        assert f.is_file(), f
        assert REPO in f.resolve().parents, f
