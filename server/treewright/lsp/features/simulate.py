"""The simulate and tasks commands: ``sim.api.simulate`` of the document in a worker process
(``lsp.longwork.simulate_job``, with $/progress and cancellation); the nodes that failed come back as
information diagnostics until the next change (``ide.insert.failed_node_spans``)."""
from __future__ import annotations

from typing import Any

from lsprotocol import types as lsp
from pygls.uris import to_fs_path

from ... import ide
from ...ide.insert import failed_node_spans
from ...taskdir import task_ids
from .. import protocol as P
from ..server import SOURCE, TreewrightServer, module_available
from .common import arg
from .configuration import task_folders
from .diagnostics import publish


def tasks(ls: TreewrightServer, args: Any = None) -> list[str]:
    return task_ids()


async def simulate(ls: TreewrightServer, args: Any = None) -> P.SimulationReport | P.NeedTask:
    if not module_available("treewright.sim.api", "simulate"):
        raise RuntimeError("Simulation is not available in this build (treewright.sim.api.simulate is missing).")
    uri = arg(args, "uri")
    doc = ls.workspace.get_text_document(uri)
    text, version = doc.source, doc.version
    task = arg(args, "task") or ide.task_comment(text)
    if not task:
        return {"needTask": True, "tasks": task_ids()}
    seeds = arg(args, "seeds") or ls.settings.get("simulationSeeds") or None
    if seeds is not None and not (isinstance(seeds, list) and all(isinstance(x, int) for x in seeds)):
        raise ValueError(f"treewright.simulationSeeds must be a list of integers, not {seeds!r}")
    report_dir = arg(args, "reportDir")
    report = await ls.run_long(f"Treewright: simulating {task}", "treewright.lsp.longwork", "simulate_job",
                               (text, task, seeds, report_dir),
                               {"task_folders": task_folders(ls),
                                "path": to_fs_path(uri) if uri.startswith("file:") else None},
                               timeout=float(ls.settings.get("simulateTimeout") or 900))
    st = ls.docs.get(uri)
    cur = ls.workspace.get_text_document(uri)
    if st is not None and cur.version == version and st.result_version == version:
        pos = ls.positions(uri, text)
        st.extra = [lsp.Diagnostic(pos.range((s, e)), msg, lsp.DiagnosticSeverity.Information,
                                   code="simulation", source=SOURCE)
                    for (s, e, msg) in failed_node_spans(text, report)]
        publish(ls, uri, st)
    return report


def register(server: TreewrightServer) -> None:
    server.command(P.TASKS)(tasks)
    server.command(P.SIMULATE)(simulate)
