"""textDocument/codeAction (quick fixes of the findings in range, and fix-all) and the fixAll command:
the findings' own fixes (``check``) and ``fix.fix_all``, as LSP edits."""
from __future__ import annotations

import asyncio
from typing import Any

from lsprotocol import types as lsp
from pygls.uris import to_fs_path

from ...bt.parse import MAX_BYTES
from ...fix import fix_all
from .. import protocol as P
from ..protocol import FIX_ALL_KIND
from ..server import Positions, TreewrightServer, make_edit, minimal_edit, too_large
from .common import arg
from .diagnostics import current_result

#: the most quick fixes one textDocument/codeAction request answers
MAX_CODE_ACTIONS = 100


def _overlaps(a: lsp.Range, b: lsp.Range) -> bool:
    return (a.start.line, a.start.character) <= (b.end.line, b.end.character) and \
        (b.start.line, b.start.character) <= (a.end.line, a.end.character)


async def code_action(ls: TreewrightServer, params: lsp.CodeActionParams):
    uri = params.text_document.uri
    doc = ls.workspace.text_documents.get(uri)
    if doc is None or not ls.is_ours(uri, doc.source):
        return None
    if too_large(doc.source):
        return []
    only = [str(getattr(k, "value", k)) for k in (params.context.only or [])]

    def wanted(kind: str) -> bool:  # LSP: a requested kind matches itself and its sub-kinds
        return not only or any(kind == k or kind.startswith(k + ".") for k in only)

    want_quick = wanted(lsp.CodeActionKind.QuickFix.value)
    want_all = wanted(FIX_ALL_KIND)
    text, core = await current_result(ls, uri)
    if text != ls.workspace.get_text_document(uri).source:
        return None  # the document moved on while we checked; the client will ask again
    codec = doc.position_codec

    def quick_fixes():
        """At most MAX_CODE_ACTIONS quick fixes for the findings overlapping the range (compared as
        offsets first: a file may hold a million findings, most far from the range)."""
        pos = Positions(text, codec)
        lo, hi = pos.offset(params.range.start), pos.offset(params.range.end)
        out: list[lsp.CodeAction] = []
        for d in core:
            if not d.fixes or d.span.end < lo or d.span.start > hi:
                continue
            rng = pos.range(d.span)
            if not _overlaps(rng, params.range):
                continue
            ldiag = next((x for x in params.context.diagnostics
                          if x.code == d.code and x.range == rng), None)
            for k, f in enumerate(d.fixes):
                out.append(lsp.CodeAction(
                    title=f.title, kind=lsp.CodeActionKind.QuickFix,
                    diagnostics=[ldiag] if ldiag else None,
                    is_preferred=(k == 0 and f.safe) or None,
                    edit=make_edit(uri, pos, f.edits)))
                if len(out) >= MAX_CODE_ACTIONS:
                    return out
        return out

    actions: list[lsp.CodeAction] = await ls.in_thread(quick_fixes) if want_quick else []
    if want_all and any(d.fixes for d in core):
        palette = await ls.in_thread(ls.palettes.palette_for, uri, text)
        res = await asyncio.get_running_loop().run_in_executor(ls.check_pool, lambda: fix_all(text, palette, path=to_fs_path(uri) if uri.startswith("file:") else None))
        e = minimal_edit(text, res.text)
        if e is not None:
            actions.append(lsp.CodeAction(
                title=f"Fix all Treewright problems ({len(res.applied)} fixes)", kind=FIX_ALL_KIND,
                edit=make_edit(uri, ls.positions(uri, text), [e])))
    return actions


async def fix_all_command(ls: TreewrightServer, args: Any = None) -> P.FixAllReply:
    uri = arg(args, "uri") if not isinstance(args, str) else args
    doc = ls.workspace.text_documents.get(uri) if isinstance(uri, str) else None
    if doc is None:
        return {"applied": [], "remaining": 0, "message": "The document is not open."}
    if not ls.is_ours(uri, doc.source):
        return {"applied": [], "remaining": 0, "message": "Not a BehaviorTree.CPP file."}
    if too_large(doc.source):
        return {"applied": [], "remaining": 1,
                "message": f"The file is larger than {MAX_BYTES // 2 ** 20} MiB: Treewright does not fix it."}
    text = doc.source
    palette = ls.palettes.palette_for(uri, text)
    res = await asyncio.get_running_loop().run_in_executor(ls.check_pool, lambda: fix_all(text, palette, path=to_fs_path(uri) if uri.startswith("file:") else None))
    e = minimal_edit(text, res.text)
    if e is not None:
        if ls.workspace.get_text_document(uri).source != text:
            raise RuntimeError("the document changed while fixing; run Fix all again")
        r = await ls.workspace_apply_edit_async(lsp.ApplyWorkspaceEditParams(
            edit=make_edit(uri, ls.positions(uri, text), [e]), label="Treewright: fix all problems"))
        if not r.applied:
            raise RuntimeError(f"the editor refused the edit: {r.failure_reason or 'no reason given'}")
    return {"applied": list(res.applied), "remaining": len(res.diagnostics)}


def register(server: TreewrightServer) -> None:
    server.feature(lsp.TEXT_DOCUMENT_CODE_ACTION, lsp.CodeActionOptions(
        code_action_kinds=[lsp.CodeActionKind.QuickFix, lsp.CodeActionKind.SourceFixAll, FIX_ALL_KIND]))(code_action)
    server.command(P.FIX_ALL)(fix_all_command)
