"""The long requests as child-process entry points (see jobs.run_job): thin adapters from the
server's plain arguments to treewright.gen.api.generate and treewright.sim.api.simulate."""
from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

from ..bt.palette import Palette
from ..gen import api as gen_api
from ..ide import Snapshot
from ..sim import api as sim_api
from ..taskdir import set_search_path


def generate_job(description: str, palette_files: list[str], task: str | None, options: dict, text: str = "",
                 progress=None, cancel=None, task_folders: list[str] | None = None):
    """Generate from a description with the editor's palettes: the setting's files, the task's
    palette (the generator adds it for task_id) and the document's own <TreeNodesModel>.
    task_folders: the editor's treewright.tasks (this worker process does not share the server's)."""
    set_search_path(task_folders)

    fields = {f.name for f in dataclasses.fields(gen_api.GenerationRequest)}
    kw: dict[str, Any] = {"description": description}
    if task:
        kw["task_id"] = task
    kw["palette_files"] = list(palette_files)
    own = Snapshot(text).document_models if text else []
    if own:
        kw["palette"] = Palette("4", own)
    for k, v in (options or {}).items():
        if k in fields and k not in ("palette", "grammar", "example"):
            kw[k] = v
    result = gen_api.generate(gen_api.GenerationRequest(**kw), progress=progress, cancel=cancel)
    if not result.text.strip():
        raise RuntimeError("the generator returned no tree")
    return result.to_dict() | {"xml": result.text}  # features.generate makes the reply (protocol.GenerateResult)


def simulate_job(text: str, task: str, seeds, report_dir, progress=None, cancel=None,
                 task_folders: list[str] | None = None, path: str | None = None):
    set_search_path(task_folders)

    report = sim_api.simulate(text, task, seeds=seeds, progress=progress, cancel=cancel, path=path,  # <include>s resolve
                              report_dir=Path(report_dir) if report_dir else None)
    return report.to_dict()  # protocol.SimulationReport
