"""The repository stands on its own (issue 11): nothing the product, its tests or its scripts run reads
outside the clone (the developers' reference folder beside it, absolute paths of a development machine),
and every data folder copied in carries its source and licence."""
from __future__ import annotations

import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
#: what would reach outside a clone: the reference folder beside it, a development machine's paths
OUTSIDE = re.compile(r"\.\./shared\b|/work/(?:shared|main|runs)\b|[/\\]\s*[\"']shared[\"']|\bparents?\[\d\]\s*/\s*[\"']shared")
CODE = (".py", ".sh", ".ts", ".mjs", ".js", ".json", ".toml", ".cfg", ".yml", ".yaml", "")


FOLDERS = ("server", "test", "scripts", "extension/src", ".ci", "package.json")


def _tracked() -> list[Path]:
    """The project's files: git's list in a checkout, else every file below the folders (an unpacked copy)."""
    try:
        out = subprocess.run(["git", "ls-files", *FOLDERS], cwd=ROOT, capture_output=True, text=True, check=True,
                             timeout=60).stdout.split()
    except (OSError, subprocess.SubprocessError):
        out = []
    if out:
        return [ROOT / f for f in out]
    skip = {"node_modules", "__pycache__", ".venv", "build", "dist"}
    files = []
    for f in FOLDERS:
        p = ROOT / f
        files += [p] if p.is_file() else [q for q in p.rglob("*") if q.is_file() and not skip & set(q.parts)]
    return files


def test_nothing_the_project_runs_reads_outside_the_clone():
    files = [p for p in _tracked() if p.suffix in CODE and p.is_file() and p.stat().st_size < 2_000_000]
    assert len(files) > 100
    found = []
    for p in files:
        try:
            text = p.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for n, line in enumerate(text.splitlines(), 1):
            if OUTSIDE.search(line):
                found.append(f"{p.relative_to(ROOT)}:{n}: {line.strip()[:120]}")
    assert found == []


def test_the_pattern_catches_the_ways_a_path_reaches_outside():
    ref = "shared"  # the reference folder's name, kept out of the literals so this file is no match itself
    for bad in [f'Path("../{ref}/data/nav2")', f'ROOT.parent / "{ref}" / "data"', f"open('/work/{ref}/notes/x.md')",
                f'HERE.parents[2] / "{ref}"']:
        assert OUTSIDE.search(bad), bad
    for ok in ['"__shared_blackboard"', "shared_with", "a shared piece", 'Path(__file__).parent / "data"']:
        assert not OUTSIDE.search(ok), ok


def test_every_copied_data_folder_says_where_it_comes_from_and_under_what_licence():
    folders = [d for d in (ROOT / "test" / "data").iterdir() if d.is_dir()] + [d for d in (ROOT / "models" / "data").iterdir() if d.is_dir()]
    assert len(folders) >= 3
    for d in folders:
        names = {p.name.upper() for p in d.iterdir()}
        assert any(n.startswith("SOURCE") for n in names), f"{d}: no SOURCE file"
        assert any(n.startswith("LICENSE") or n.startswith("LICENCE") for n in names), f"{d}: no LICENSE file"
