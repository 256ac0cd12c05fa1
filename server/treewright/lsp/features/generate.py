"""The generate command: a tree from a description (the argument, the `<!-- Generate: ... -->` comment at the
cursor, or the selection), made by ``gen.api.generate`` in a worker process (``lsp.longwork.generate_job``,
with $/progress and cancellation) and inserted with ``ide.insert.insertion``."""
from __future__ import annotations

from typing import Any

from lsprotocol import types as lsp

from ... import ide
from ...ide.insert import insertion
from .. import protocol as P
from ..server import TreewrightServer, make_edit, minimal_edit, module_available
from .common import arg
from .configuration import task_folders


async def generate(ls: TreewrightServer, args: Any = None) -> P.GenerateResult | P.NeedDescription:
    if not module_available("treewright.gen.api", "generate"):
        raise RuntimeError("Generation is not available in this build (treewright.gen.api.generate is missing).")
    uri = arg(args, "uri")
    doc = ls.workspace.get_text_document(uri)
    text = doc.source
    pos = ls.positions(uri, text)
    position = arg(args, "position")
    offset = pos.offset(lsp.Position(position["line"], position["character"])) if position else len(text)
    description = (arg(args, "description") or "").strip()
    insert_at = offset
    if not description:
        found = ide.generate_comment(text, offset)
        if found:
            description, insert_at = found
    sel = arg(args, "selection")
    if not description and sel:
        s = pos.offset(lsp.Position(sel["start"]["line"], sel["start"]["character"]))
        e = pos.offset(lsp.Position(sel["end"]["line"], sel["end"]["character"]))
        description = text[s:e].strip()
        nl = text.find("\n", e)
        insert_at = len(text) if nl < 0 else nl + 1
    if not description:
        return {"needDescription": True}
    palette_files = ls.palettes.files(uri)
    task = ide.task_comment(text)
    options = {}
    if isinstance(ls.settings.get("model"), str) and ls.settings["model"].strip():
        options["model"] = ls.settings["model"].strip()  # setting treewright.model: a folder, or "embedded"
    if isinstance(ls.settings.get("generateOptions"), dict):
        options.update(ls.settings["generateOptions"])  # e.g. {"max_new_tokens": 400, "repair": 1}
    options.update(arg(args, "options") or {})
    result = await ls.run_long("Treewright: generating a tree", "treewright.lsp.longwork", "generate_job",
                               (description, palette_files, task, options, text), {"task_folders": task_folders(ls)},
                               timeout=float(ls.settings.get("generateTimeout") or 900))
    new_text = insertion(text, insert_at, result["xml"])
    if ls.workspace.get_text_document(uri).source != text:
        raise RuntimeError("the document changed during generation; the tree was not inserted")
    e = minimal_edit(text, new_text)
    if e is not None:
        r = await ls.workspace_apply_edit_async(lsp.ApplyWorkspaceEditParams(
            edit=make_edit(uri, pos, [e]), label="Treewright: generated tree"))
        if not r.applied:
            raise RuntimeError(f"the editor refused the edit: {r.failure_reason or 'no reason given'}")
    drop = {"xml", "prompt", "attempts", "raw"}
    return {k: v for k, v in result.items() if k not in drop} | {
        "description": description, "attempts": len(result.get("attempts") or [])}


def register(server: TreewrightServer) -> None:
    server.command(P.GENERATE)(generate)
