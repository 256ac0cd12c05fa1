"""Cells of an evaluation and the folder that keeps them.

A cell is one (model, task, shots, mode, seed). Its key is a file name:
``<model>__<task>__<shots>shot__<mode>__seed<seed>``. A finished cell is
``DIR/cells/<key>.json`` (written last, atomically) with the exact tree judged
beside it in ``DIR/cells/<key>.xml``. The JSON file is the contract between the
runner, the report and any outside scheduler: a cell whose JSON exists (and
whose model fingerprint matches) is done and is never recomputed.
"""
from __future__ import annotations

import hashlib
import json
import os
import re
from dataclasses import asdict, dataclass
from pathlib import Path

from ..atomic import write_text

#: evaluation modes, in the order the report shows them
MODES = ("raw", "fixed", "constrained", "repair", "search")
MODE_TEXT = {
    "raw": "unconstrained generation, no fixes (the paper's ZS / OS)",
    "fixed": "unconstrained + the paper's static analysis fixes (the paper's OS+SA)",
    "constrained": "grammar-constrained decoding, no fixes, no re-prompt",
    "repair": "grammar-constrained + check / fix / re-prompt with the diagnostics (up to 2 re-prompts)",
    "search": "the default of `treewright generate --task`: K candidates (--samples) in one batch under the grammar (the first "
              "greedy), ranked by the validator, coverage and the simulator under the task's seeds, then repair",
}
#: modes that share one generation (raw/fixed: the unconstrained one; constrained/repair: the constrained one)
GENERATION_OF = {"raw": "free", "fixed": "free", "constrained": "grammar", "repair": "grammar", "search": "search"}

CELL_FORMAT = 1


def slug(text: str) -> str:
    s = re.sub(r"[^A-Za-z0-9.+-]+", "-", text).strip("-.")
    return s or "x"


def model_label(model: str, adapter: str | None = None) -> str:
    """A file-name-safe label for a model (and an adapter given on the command line)."""
    p = Path(os.path.expanduser(model))
    if os.sep in model or model.startswith(".") or p.is_dir():
        h = hashlib.sha256(str(p.resolve()).encode()).hexdigest()[:6]
        label = f"{slug(p.name)}-{h}"
    else:
        label = slug(model)
    if adapter is not None:
        a = str(adapter)
        label += "+" + ("noadapter" if a.lower() == "none" else slug(Path(a).name))
    return label


@dataclass(frozen=True)
class Cell:
    model: str  # what --model was given (config name or folder)
    task: str
    shots: int
    mode: str
    seed: int
    adapter: str | None = None  # --adapter, None: the model config's

    @property
    def model_label(self) -> str:
        return model_label(self.model, self.adapter)

    @property
    def key(self) -> str:
        return f"{self.model_label}__{self.task}__{self.shots}shot__{self.mode}__seed{self.seed}"

    @property
    def group(self) -> tuple:
        """Cells with the same group run in one job: they share their generations."""
        return (self.model, self.adapter, self.task, self.shots, self.seed)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "Cell":
        return cls(d["model"], d["task"], int(d["shots"]), d["mode"], int(d["seed"]), d.get("adapter"))


def plan(models: list[str], tasks: list[str], shots: list[int], modes: list[str], seeds: list[int],
         adapter: str | None = None) -> list[Cell]:
    bad = [m for m in modes if m not in MODES]
    if bad:
        raise ValueError(f"unknown mode(s) {', '.join(bad)}; expected some of {', '.join(MODES)}")
    bad_s = [s for s in shots if s not in (0, 1)]
    if bad_s:
        raise ValueError(f"--shots takes 0 and/or 1, not {bad_s}")
    ordered_modes = [m for m in MODES if m in modes]
    # column-first: every task of one prompt style (in the order given) before the next style, so that a
    # partial run already fills whole columns of the paper's tables
    shots = list(dict.fromkeys(shots))
    return [Cell(m, t, s, mode, seed, adapter)
            for m in models for s in shots for seed in seeds for t in tasks for mode in ordered_modes]


def write_atomic(path: Path, text: str) -> None:
    """Write a cell file whole or not at all (treewright.atomic: temporary file, fsync, rename; mode kept)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text(path, text)


class CellStore:
    """DIR/cells/<key>.json + <key>.xml (+ <key>.raw.txt: the model's whole answer)."""

    def __init__(self, out_dir: Path | str):
        self.root = Path(out_dir)
        self.dir = self.root / "cells"

    def json_path(self, cell: Cell) -> Path:
        return self.dir / f"{cell.key}.json"

    def tree_path(self, cell: Cell) -> Path:
        return self.dir / f"{cell.key}.xml"

    def load(self, cell: Cell) -> dict | None:
        p = self.json_path(cell)
        try:
            return json.loads(p.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None

    def is_done(self, cell: Cell, fingerprint: str | None = None, retry_failed: bool = False) -> bool:
        rec = self.load(cell)
        if rec is None:
            return False
        if retry_failed and rec.get("status") != "done":
            return False
        if fingerprint is not None and rec.get("fingerprint") not in (None, fingerprint):
            return False
        return True

    def write(self, cell: Cell, record: dict, tree: str | None, raw: str | None = None) -> Path:
        """The tree first, the JSON last: a JSON file means a finished cell."""
        if tree is not None:
            write_atomic(self.tree_path(cell), tree)
            record["tree_file"] = self.tree_path(cell).name
        else:
            record["tree_file"] = None
            try:
                self.tree_path(cell).unlink()
            except OSError:
                pass
        if raw is not None:
            p = self.dir / f"{cell.key}.raw.txt"
            write_atomic(p, raw)
            record["raw_file"] = p.name
        write_atomic(self.json_path(cell), json.dumps(record, indent=1, sort_keys=False))
        return self.json_path(cell)

    def import_files(self, files: dict[str, str]) -> None:
        """Write cell files computed elsewhere (run_cells_portable): trees first, JSON records last."""
        for name in sorted(files, key=lambda n: n.endswith(".json")):
            if "/" in name or name.startswith("."):
                raise ValueError(f"not a cell file name: {name!r}")
            write_atomic(self.dir / name, files[name])

    def records(self) -> list[dict]:
        """Every finished cell in the folder (sorted by key)."""
        out = []
        if not self.dir.is_dir():
            return out
        for p in sorted(self.dir.glob("*.json")):
            try:
                rec = json.loads(p.read_text(encoding="utf-8"))
            except (OSError, ValueError):
                continue
            if isinstance(rec, dict) and "cell" in rec:
                rec["_file"] = p.name
                out.append(rec)
        return out

    def tree(self, record: dict) -> str | None:
        name = record.get("tree_file")
        if not name:
            return None
        try:
            return (self.dir / name).read_text(encoding="utf-8")
        except OSError:
            return None
