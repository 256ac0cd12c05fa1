"""LSP features of the Treewright server: each handler converts, calls the core, converts back."""
from __future__ import annotations

import asyncio
import logging
from typing import Any

from lsprotocol import types as lsp

from .. import ide
from ..ide.insert import failed_node_spans, insertion
from ..fix import fix_all
from pygls.uris import to_fs_path
from ..bt.parse import MAX_BYTES
from ..taskdir import task_ids
from . import protocol as P
from .protocol import FIX_ALL_KIND
from .server import (MAX_CODE_ACTIONS,
                     SOURCE, _COMPLETION_KIND, _SYMBOL_KIND, Positions, TreewrightServer, make_edit, minimal_edit,
                     module_available, too_large)

log = logging.getLogger("treewright.lsp")

#: the most locations one definition request answers (a key written a million times)
MAX_LOCATIONS = 1000


def _arg(params: Any, name: str, default=None):
    if isinstance(params, dict):
        return params.get(name, default)
    return getattr(params, name, default)


def _overlaps(a: lsp.Range, b: lsp.Range) -> bool:
    return (a.start.line, a.start.character) <= (b.end.line, b.end.character) and \
        (b.start.line, b.start.character) <= (a.end.line, a.end.character)


def create_server(debounce: float = 0.0) -> TreewrightServer:
    server = TreewrightServer(debounce=debounce)

    # ---- lifecycle and settings --------------------------------------------------------------
    @server.feature(lsp.INITIALIZED)
    async def initialized(ls: TreewrightServer, params: lsp.InitializedParams):
        opts = ls.protocol.initialization_options if hasattr(ls.protocol, "initialization_options") else None
        initial = opts.get("settings") if isinstance(opts, dict) else None
        await ls.load_settings(initial)
        ls.recheck_all()
        asyncio.ensure_future(ls.register_file_watchers())

    @server.feature(lsp.SHUTDOWN)
    def shutdown(ls: TreewrightServer, params=None):
        from .jobs import stop_all

        # Cancel requests still running (a generation, a simulation) before pygls does: pygls 2.1
        # cancels them while iterating its own dict of futures, and a cancelled request removes
        # itself from that dict ("dictionary changed size during iteration").
        proto = ls.protocol
        for msg_id, fut in list(getattr(proto, "_request_futures", {}).items()):
            if msg_id != getattr(proto, "msg_id", None) and not fut.done():
                fut.cancel()
        stop_all()

    @server.feature(lsp.WORKSPACE_DID_CHANGE_CONFIGURATION)
    async def did_change_configuration(ls: TreewrightServer, params: lsp.DidChangeConfigurationParams):
        s = params.settings
        await ls.load_settings(s.get("treewright") if isinstance(s, dict) else None)
        ls.recheck_all()

    @server.feature(lsp.WORKSPACE_DID_CHANGE_WATCHED_FILES)
    async def did_change_watched_files(ls: TreewrightServer, params: lsp.DidChangeWatchedFilesParams):
        await ls.files_changed(list(params.changes or []))

    # ---- document sync ----------------------------------------------------------------------
    @server.feature(lsp.TEXT_DOCUMENT_DID_OPEN)
    def did_open(ls: TreewrightServer, params: lsp.DidOpenTextDocumentParams):
        ls.schedule(params.text_document.uri)

    @server.feature(lsp.TEXT_DOCUMENT_DID_CHANGE)
    def did_change(ls: TreewrightServer, params: lsp.DidChangeTextDocumentParams):
        ls.schedule(params.text_document.uri)

    @server.feature(lsp.TEXT_DOCUMENT_DID_CLOSE)
    def did_close(ls: TreewrightServer, params: lsp.DidCloseTextDocumentParams):
        uri = params.text_document.uri
        st = ls.close(uri)
        if st is not None and st.published:
            ls.text_document_publish_diagnostics(lsp.PublishDiagnosticsParams(uri, []))

    async def on_snapshot(ls: TreewrightServer, uri: str, work, empty=None):
        """work(snapshot, positions) in a feature thread, for an open BT document within the size limit;
        `empty` for anything else (other XML, a file not open, a text over 20 MiB)."""
        opened = ls.open_text(uri)
        if opened is None:
            return empty
        text, _version, codec = opened

        def run():
            snap = ls.snapshot_of(uri, text)
            return work(snap, Positions(text, codec, snap.index))

        return await ls.in_thread(run)

    # ---- code actions -------------------------------------------------------------------------
    @server.feature(lsp.TEXT_DOCUMENT_CODE_ACTION, lsp.CodeActionOptions(
        code_action_kinds=[lsp.CodeActionKind.QuickFix, lsp.CodeActionKind.SourceFixAll, FIX_ALL_KIND]))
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
        text, core = await ls.current_result(uri)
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
            palette = await ls.in_thread(ls.palette_for, uri, text)
            res = await asyncio.get_running_loop().run_in_executor(ls.check_pool, lambda: fix_all(text, palette, path=to_fs_path(uri) if uri.startswith("file:") else None))
            e = minimal_edit(text, res.text)
            if e is not None:
                actions.append(lsp.CodeAction(
                    title=f"Fix all Treewright problems ({len(res.applied)} fixes)", kind=FIX_ALL_KIND,
                    edit=make_edit(uri, ls.positions(uri, text), [e])))
        return actions

    # ---- completion, hover, symbols, definition ----------------------------------------------
    @server.feature(lsp.TEXT_DOCUMENT_COMPLETION, lsp.CompletionOptions(trigger_characters=["<", " ", '"', "{"]))
    async def completion(ls: TreewrightServer, params: lsp.CompletionParams):
        def work(snap, pos):
            items = []
            for c in ide.complete(snap, pos.offset(params.position)):
                items.append(lsp.CompletionItem(
                    label=c.label, kind=_COMPLETION_KIND.get(c.kind), detail=c.detail,
                    documentation=lsp.MarkupContent(lsp.MarkupKind.Markdown, c.documentation) if c.documentation else None,
                    sort_text=c.sort or None, filter_text=c.filter_text,
                    insert_text_format=lsp.InsertTextFormat.Snippet if c.snippet else lsp.InsertTextFormat.PlainText,
                    text_edit=lsp.TextEdit(pos.range(c.replace), c.insert_text)))
            return lsp.CompletionList(is_incomplete=False, items=items)

        uri = params.text_document.uri
        empty = lsp.CompletionList(is_incomplete=False, items=[]) if ls.is_open_but_too_large(uri) else None
        return await on_snapshot(ls, uri, work, empty)

    @server.feature(lsp.TEXT_DOCUMENT_HOVER)
    async def hover(ls: TreewrightServer, params: lsp.HoverParams):
        def work(snap, pos):
            h = ide.hover(snap, pos.offset(params.position))
            if h is None:
                return None
            md, span = h
            return lsp.Hover(lsp.MarkupContent(lsp.MarkupKind.Markdown, md), pos.range(span))

        return await on_snapshot(ls, params.text_document.uri, work)

    def to_symbol(pos, s: ide.Symbol) -> lsp.DocumentSymbol:
        return lsp.DocumentSymbol(
            name=s.name or "?", kind=_SYMBOL_KIND.get(s.kind, lsp.SymbolKind.Object), range=pos.range(s.span),
            selection_range=pos.range(s.selection), detail=s.detail or None,
            children=[to_symbol(pos, c) for c in s.children])

    @server.feature(lsp.TEXT_DOCUMENT_DOCUMENT_SYMBOL)
    async def document_symbol(ls: TreewrightServer, params: lsp.DocumentSymbolParams):
        uri = params.text_document.uri
        return await on_snapshot(ls, uri, lambda snap, pos: [to_symbol(pos, s) for s in ide.symbols(snap)],
                                 [] if ls.is_open_but_too_large(uri) else None)

    @server.feature(lsp.TEXT_DOCUMENT_DEFINITION)
    async def definition(ls: TreewrightServer, params: lsp.DefinitionParams):
        def work(snap, pos):
            spans = ide.definition(snap, pos.offset(params.position))[:MAX_LOCATIONS]
            return [lsp.Location(params.text_document.uri, pos.range(s)) for s in spans] or None

        return await on_snapshot(ls, params.text_document.uri, work)

    # ---- commands -------------------------------------------------------------------------------
    @server.command(P.TREE_GRAPH)
    async def tree_graph(ls: TreewrightServer, args: Any = None) -> P.TreeGraphReply:
        uri = _arg(args, "uri") if not isinstance(args, str) else args
        if not uri:
            raise ValueError("treeGraph needs {uri}")
        if ls.is_open_but_too_large(uri):
            return {"trees": [], "main": None, "wellFormed": False, "tooLarge": True,
                    "message": f"The file is larger than {MAX_BYTES // 2 ** 20} MiB: Treewright does not show it."}

        def work(snap, pos):
            g = ide.tree_graph(snap)

            def conv(node):
                s, e = node.pop("span")
                node["range"] = _range_json(pos.range((s, e)))
                for c in node.get("children", []):
                    conv(c)

            for t in g["trees"]:
                conv(t)
            return g

        version = ls.workspace.text_documents[uri].version if uri in ls.workspace.text_documents else None
        g = await on_snapshot(ls, uri, work)
        if g is None:
            return {"trees": [], "main": None, "wellFormed": False, "notBehaviorTree": True}
        g["version"] = version
        return g

    @server.command(P.FIX_ALL)
    async def fix_all_command(ls: TreewrightServer, args: Any = None) -> P.FixAllReply:
        uri = _arg(args, "uri") if not isinstance(args, str) else args
        doc = ls.workspace.text_documents.get(uri) if isinstance(uri, str) else None
        if doc is None:
            return {"applied": [], "remaining": 0, "message": "The document is not open."}
        if not ls.is_ours(uri, doc.source):
            return {"applied": [], "remaining": 0, "message": "Not a BehaviorTree.CPP file."}
        if too_large(doc.source):
            return {"applied": [], "remaining": 1,
                    "message": f"The file is larger than {MAX_BYTES // 2 ** 20} MiB: Treewright does not fix it."}
        text = doc.source
        palette = ls.palette_for(uri, text)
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

    @server.command(P.TASKS)
    def tasks(ls: TreewrightServer, args: Any = None) -> list[str]:
        return task_ids()

    @server.command(P.GENERATE)
    async def generate(ls: TreewrightServer, args: Any = None) -> P.GenerateResult | P.NeedDescription:
        if not module_available("treewright.gen.api", "generate"):
            raise RuntimeError("Generation is not available in this build (treewright.gen.api.generate is missing).")
        uri = _arg(args, "uri")
        doc = ls.workspace.get_text_document(uri)
        text = doc.source
        pos = ls.positions(uri, text)
        position = _arg(args, "position")
        offset = pos.offset(lsp.Position(position["line"], position["character"])) if position else len(text)
        description = (_arg(args, "description") or "").strip()
        insert_at = offset
        if not description:
            found = ide.generate_comment(text, offset)
            if found:
                description, insert_at = found
        sel = _arg(args, "selection")
        if not description and sel:
            s = pos.offset(lsp.Position(sel["start"]["line"], sel["start"]["character"]))
            e = pos.offset(lsp.Position(sel["end"]["line"], sel["end"]["character"]))
            description = text[s:e].strip()
            nl = text.find("\n", e)
            insert_at = len(text) if nl < 0 else nl + 1
        if not description:
            return {"needDescription": True}
        palette_files = ls.palette_files(uri)
        task = ide.task_comment(text)
        options = {}
        if isinstance(ls.settings.get("model"), str) and ls.settings["model"].strip():
            options["model"] = ls.settings["model"].strip()  # setting treewright.model: a folder, or "embedded"
        if isinstance(ls.settings.get("generateOptions"), dict):
            options.update(ls.settings["generateOptions"])  # e.g. {"max_new_tokens": 400, "repair": 1}
        options.update(_arg(args, "options") or {})
        result = await ls.run_long("Treewright: generating a tree", "treewright.lsp.longwork", "generate_job",
                                   (description, palette_files, task, options, text), {"task_folders": ls.task_folders()},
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

    @server.command(P.SIMULATE)
    async def simulate(ls: TreewrightServer, args: Any = None) -> P.SimulationReport | P.NeedTask:
        if not module_available("treewright.sim.api", "simulate"):
            raise RuntimeError("Simulation is not available in this build (treewright.sim.api.simulate is missing).")
        uri = _arg(args, "uri")
        doc = ls.workspace.get_text_document(uri)
        text, version = doc.source, doc.version
        task = _arg(args, "task") or ide.task_comment(text)
        if not task:
            return {"needTask": True, "tasks": task_ids()}
        seeds = _arg(args, "seeds") or ls.settings.get("simulationSeeds") or None
        if seeds is not None and not (isinstance(seeds, list) and all(isinstance(x, int) for x in seeds)):
            raise ValueError(f"treewright.simulationSeeds must be a list of integers, not {seeds!r}")
        report_dir = _arg(args, "reportDir")
        report = await ls.run_long(f"Treewright: simulating {task}", "treewright.lsp.longwork", "simulate_job",
                                   (text, task, seeds, report_dir),
                                   {"task_folders": ls.task_folders(),
                                    "path": to_fs_path(uri) if uri.startswith("file:") else None},
                                   timeout=float(ls.settings.get("simulateTimeout") or 900))
        st = ls.docs.get(uri)
        cur = ls.workspace.get_text_document(uri)
        if st is not None and cur.version == version and st.result_version == version:
            pos = ls.positions(uri, text)
            st.extra = [lsp.Diagnostic(pos.range((s, e)), msg, lsp.DiagnosticSeverity.Information,
                                       code="simulation", source=SOURCE)
                        for (s, e, msg) in failed_node_spans(text, report)]
            ls.publish(uri, st)
        return report

    from .live import register as register_live  # live monitor and replay commands

    register_live(server)
    return server


def _range_json(r: lsp.Range) -> dict:
    return {"start": {"line": r.start.line, "character": r.start.character},
            "end": {"line": r.end.line, "character": r.end.character}}
