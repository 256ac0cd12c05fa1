"""The Treewright language server: LSP wiring over the core, nothing more.

BT knowledge lives in ``treewright.check`` / ``treewright.fix`` (diagnostics, fixes) and
``treewright.ide`` (completion, hover, outline, definitions, tree graph); this module turns LSP
requests into those calls and their results into LSP types.

Diagnostics: every open/change marks the document dirty; one worker per document checks the newest
text in a thread (never more than one check of a document at a time; changes that arrive meanwhile
coalesce into the next check) and publishes only if the document is still at the version it
checked, so a stale result never lands over a newer text.
"""
from __future__ import annotations

import asyncio
import contextvars
import glob
import importlib
import logging
import os
import threading
import uuid
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from lsprotocol import types as lsp
from pygls.lsp.server import LanguageServer
from pygls.protocol import LanguageServerProtocol
from pygls.uris import to_fs_path

from .. import __version__
from ..bt.document import is_bt_document
from ..bt.palette import Palette, PaletteError
from ..bt.text import Span, TextEdit, TextIndex
from ..cancel import Cancelled
from ..check import check_text
from ..check.diagnostic import Severity
from .. import ide
from .jobs import JobError, run_job

log = logging.getLogger("treewright.lsp")

CMD_FIX_ALL = "treewright.server.fixAll"
CMD_TREE_GRAPH = "treewright.server.treeGraph"
CMD_GENERATE = "treewright.generate"
CMD_SIMULATE = "treewright.simulate"
CMD_TASKS = "treewright.server.tasks"
FIX_ALL_KIND = "source.fixAll.treewright"
SOURCE = "treewright"

_SEVERITY = {
    Severity.ERROR: lsp.DiagnosticSeverity.Error,
    Severity.WARNING: lsp.DiagnosticSeverity.Warning,
    Severity.INFORMATION: lsp.DiagnosticSeverity.Information,
    Severity.HINT: lsp.DiagnosticSeverity.Hint,
}
_SYMBOL_KIND = {
    "tree": lsp.SymbolKind.Class,
    "models": lsp.SymbolKind.Namespace,
    "model": lsp.SymbolKind.Interface,
    "control": lsp.SymbolKind.Namespace,
    "decorator": lsp.SymbolKind.Operator,
    "action": lsp.SymbolKind.Function,
    "condition": lsp.SymbolKind.Boolean,
    "subtree": lsp.SymbolKind.Module,
}
_COMPLETION_KIND = {
    "node": lsp.CompletionItemKind.Class,
    "subtree": lsp.CompletionItemKind.Module,
    "structure": lsp.CompletionItemKind.Snippet,
    "port": lsp.CompletionItemKind.Property,
    "attribute": lsp.CompletionItemKind.Field,
    "key": lsp.CompletionItemKind.Variable,
    "value": lsp.CompletionItemKind.Value,
    "tree": lsp.CompletionItemKind.Reference,
}


class Positions:
    """Offsets <-> LSP positions in the client's units (UTF-16 by default)."""

    def __init__(self, text: str, codec, index: TextIndex | None = None):
        self.text = text
        self.codec = codec
        self.index = index or TextIndex(text)

    def position(self, offset: int) -> lsp.Position:
        line, col = self.index.position(offset)
        start = self.index.line_starts[line]
        seg = self.text[start:start + col]
        return lsp.Position(line, col if seg.isascii() else self.codec.client_num_units(seg))

    def range(self, span: Span | tuple) -> lsp.Range:
        s, e = (span.start, span.end) if isinstance(span, Span) else span
        return lsp.Range(self.position(s), self.position(e))

    def offset(self, pos: lsp.Position) -> int:
        starts = self.index.line_starts
        if pos.line >= len(starts):
            return len(self.text)
        start = starts[pos.line]
        end = starts[pos.line + 1] - 1 if pos.line + 1 < len(starts) else len(self.text)
        seg = self.text[start:end]
        if seg.isascii():
            return start + min(pos.character, len(seg))
        units = 0
        for k, ch in enumerate(seg):
            if units >= pos.character:
                return start + k
            units += self.codec.client_num_units(ch)
        return end


@dataclass
class DocState:
    dirty: bool = False
    worker: asyncio.Task | None = None
    result_version: int | None = None
    result_text: str | None = None
    diagnostics: list = field(default_factory=list)  # core Diagnostics of result_version
    lsp_diagnostics: list = field(default_factory=list)
    extra: list = field(default_factory=list)  # e.g. simulation findings, until the next change
    published: bool = False


#: the JSON-RPC id of the request being handled (each message runs in its own context)
REQUEST_ID: contextvars.ContextVar = contextvars.ContextVar("treewright_request_id", default=None)


class TreewrightProtocol(LanguageServerProtocol):
    """pygls 2.1 runs workspace/executeCommand through a built-in that awaits the command in a
    separate task, so $/cancelRequest cancels only the outer future and never reaches a running
    command. This records each request's id and forwards a cancel to the long job it started."""

    def _handle_request(self, msg_id, method_name, params):
        REQUEST_ID.set(msg_id)
        return super()._handle_request(msg_id, method_name, params)

    def _handle_cancel_notification(self, msg_id):
        ev = getattr(self._server, "cancel_events", {}).get(msg_id)
        if ev is not None:
            ev.set()
        return super()._handle_cancel_notification(msg_id)


class TreewrightServer(LanguageServer):
    def __init__(self, debounce: float = 0.0):
        super().__init__("treewright", __version__, text_document_sync_kind=lsp.TextDocumentSyncKind.Incremental,
                         protocol_cls=TreewrightProtocol)
        self.cancel_events: dict[Any, threading.Event] = {}
        self.debounce = debounce
        self.settings: dict[str, Any] = {}
        self.docs: dict[str, DocState] = {}
        self.check_pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="treewright-check")
        self.job_pool = ThreadPoolExecutor(max_workers=2, thread_name_prefix="treewright-job")
        self._palettes: dict[tuple, Palette] = {}
        self.palette_errors: list[str] = []
        self.jobs_running = 0

    # ---- documents -----------------------------------------------------------------------------
    def is_ours(self, uri: str, text: str | None = None) -> bool:
        if uri.lower().endswith(".btproj"):
            return True
        if not (uri.lower().endswith(".xml") or uri.startswith("untitled:")):
            return False
        if text is None:
            text = self.workspace.get_text_document(uri).source
        return is_bt_document(text)

    def positions(self, uri: str, text: str | None = None, index: TextIndex | None = None) -> Positions:
        doc = self.workspace.get_text_document(uri)
        return Positions(doc.source if text is None else text, doc.position_codec, index)

    def schedule(self, uri: str) -> None:
        st = self.docs.setdefault(uri, DocState())
        st.dirty = True
        st.extra = []
        if st.worker is None or st.worker.done():
            st.worker = asyncio.ensure_future(self._diagnose_loop(uri, st))

    async def _diagnose_loop(self, uri: str, st: DocState) -> None:
        loop = asyncio.get_running_loop()
        while st.dirty:
            st.dirty = False
            # let edits already on the wire arrive, then take them all at once (debounce 0 by default:
            # with one check in flight per document, edits that arrive meanwhile coalesce anyway)
            await asyncio.sleep(self.debounce)
            st.dirty = False
            if self.docs.get(uri) is not st:
                return  # closed
            doc = self.workspace.get_text_document(uri)
            version, text = doc.version, doc.source
            if not self.is_ours(uri, text):
                if st.published:
                    self.text_document_publish_diagnostics(lsp.PublishDiagnosticsParams(uri, [], version))
                    st.published = False
                st.result_version, st.result_text, st.diagnostics, st.lsp_diagnostics = version, text, [], []
                continue
            palette = self.palette_for(uri, text)
            try:
                core, diags = await loop.run_in_executor(self.check_pool, self._check, uri, text, palette)
            except Exception as e:  # a bug in a rule must not stop diagnostics: say so in the file
                log.exception("check failed")
                core, diags = [], [lsp.Diagnostic(lsp.Range(lsp.Position(0, 0), lsp.Position(0, 0)),
                                                  f"Treewright could not check this file: {type(e).__name__}: {e}",
                                                  lsp.DiagnosticSeverity.Error, source=SOURCE, code="internal")]
            if self.docs.get(uri) is not st:
                return
            cur = self.workspace.get_text_document(uri)
            if cur.version != version:
                st.dirty = True  # stale: never publish it; check the newer text
                continue
            st.result_version, st.result_text, st.diagnostics, st.lsp_diagnostics = version, text, core, diags
            self.publish(uri, st)

    def publish(self, uri: str, st: DocState) -> None:
        self.text_document_publish_diagnostics(
            lsp.PublishDiagnosticsParams(uri, list(st.lsp_diagnostics) + list(st.extra), st.result_version))
        st.published = True

    def _check(self, uri: str, text: str, palette: Palette):
        path = to_fs_path(uri) if uri.startswith("file:") else None  # resolves <include path=...> like the CLI
        _, core = check_text(text, palette, path=path)
        pos = self.positions(uri, text)
        out = []
        for k, d in enumerate(core):
            out.append(lsp.Diagnostic(
                range=pos.range(d.span), message=d.message, severity=_SEVERITY.get(d.severity, lsp.DiagnosticSeverity.Error),
                code=d.code, source=SOURCE, data={"index": k, "fixes": len(d.fixes)},
            ))
        for msg in self.palette_errors:
            out.append(lsp.Diagnostic(lsp.Range(lsp.Position(0, 0), lsp.Position(0, 0)), msg,
                                      lsp.DiagnosticSeverity.Warning, code="palette", source=SOURCE))
        return core, out

    async def current_result(self, uri: str):
        """Core diagnostics of the document's current text (checked now if the last result is older)."""
        doc = self.workspace.get_text_document(uri)
        st = self.docs.setdefault(uri, DocState())
        if st.result_version == doc.version and st.result_text == doc.source:
            return doc.source, st.diagnostics
        text = doc.source
        core, _ = await asyncio.get_running_loop().run_in_executor(
            self.check_pool, self._check, uri, text, self.palette_for(uri, text))
        return text, core

    # ---- settings and palettes -----------------------------------------------------------------
    def folder_for(self, uri: str) -> str | None:
        path = to_fs_path(uri) or ""
        best = None
        for f in self.workspace.folders.values():
            fp = to_fs_path(f.uri) or ""
            if fp and (path == fp or path.startswith(fp.rstrip(os.sep) + os.sep)) and (best is None or len(fp) > len(best)):
                best = fp
        if best is None and self.workspace.root_path:
            best = self.workspace.root_path
        return best

    def palette_files(self, uri: str) -> list[str]:
        globs = self.settings.get("palettes") or []
        if isinstance(globs, str):
            globs = [globs]
        base = self.folder_for(uri) or (os.path.dirname(to_fs_path(uri) or "") or os.getcwd())
        files: list[str] = []
        for g in globs:
            if not isinstance(g, str) or not g.strip():
                continue
            pattern = os.path.expanduser(g) if os.path.isabs(os.path.expanduser(g)) else os.path.join(base, g)
            hits = sorted(glob.glob(pattern, recursive=True))
            if not hits and not glob.has_magic(g):
                hits = [pattern]  # a plain path that does not exist: PaletteError says so
            files.extend(h for h in hits if h not in files)
        return files

    def palette_for(self, uri: str, text: str) -> Palette:
        files = self.palette_files(uri)
        task = ide.task_comment(text)
        if task:
            try:
                from ..taskdir import task_palette

                tp = task_palette(task)
                if tp.is_file():
                    files.append(str(tp))
            except KeyError:
                pass
        key = []
        for f in files:
            try:
                key.append((f, os.stat(f).st_mtime_ns))
            except OSError:
                key.append((f, None))
        key = tuple(key)
        pal = self._palettes.get(key)
        if pal is None:
            errors = []
            models = []
            from ..bt.palette import load_palette_file

            for f in files:
                try:
                    models.extend(load_palette_file(f))
                except PaletteError as e:
                    errors.append(f"Palette not loaded: {e}")
            pal = Palette("4", models)
            errors.extend(f"Palette {c.source}: {pal.conflict_message(c)}" for c in pal.conflicts)
            pal.errors = errors  # type: ignore[attr-defined]
            if len(self._palettes) > 32:
                self._palettes.clear()
            self._palettes[key] = pal
        self.palette_errors = list(getattr(pal, "errors", []))
        return pal

    async def load_settings(self) -> None:
        caps = self.client_capabilities
        if caps and caps.workspace and caps.workspace.configuration:
            try:
                res = await asyncio.wait_for(self.workspace_configuration_async(
                    lsp.ConfigurationParams(items=[lsp.ConfigurationItem(section="treewright")])), 10)
                if res and isinstance(res[0], dict):
                    self.settings = res[0]
            except Exception as e:
                log.warning("workspace/configuration failed: %s", e)
        self.apply_task_folders()

    def task_folders(self) -> list[str]:
        """The setting treewright.tasks: folders of tasks (each holding <id>/task.json), relative ones
        taken relative to the workspace folder."""
        folders = self.settings.get("tasks") or []
        if isinstance(folders, str):
            folders = [folders]
        base = self.workspace.root_path or os.getcwd()
        return [os.path.join(base, os.path.expanduser(f)) for f in folders if isinstance(f, str) and f.strip()]

    def apply_task_folders(self) -> None:
        from ..taskdir import set_search_path

        set_search_path(self.task_folders())

    def recheck_all(self) -> None:
        for uri in list(self.docs):
            if uri in self.workspace.text_documents:
                self.schedule(uri)

    # ---- long requests ---------------------------------------------------------------------------
    async def run_long(self, title: str, module: str, function: str, args: tuple, kwargs: dict,
                       timeout: float | None = None) -> Any:
        """Run a long request in a child process with $/progress and cancellation."""
        cancel = threading.Event()
        request_id = REQUEST_ID.get()
        if request_id is not None:
            self.cancel_events[request_id] = cancel  # $/cancelRequest of this request stops the job
        token = None
        caps = self.client_capabilities
        loop = asyncio.get_running_loop()
        if caps and caps.window and caps.window.work_done_progress:
            token = f"treewright-{uuid.uuid4().hex[:12]}"
            try:
                await asyncio.wait_for(self.work_done_progress.create_async(token), 5)
                self.work_done_progress.begin(token, lsp.WorkDoneProgressBegin(title=title, cancellable=True, percentage=0))
                fut = self.work_done_progress.tokens.get(token)
                if fut is not None:
                    fut.add_done_callback(lambda f: cancel.set() if f.cancelled() else None)
            except Exception as e:
                log.warning("progress not available: %s", e)
                token = None

        def progress(message: str, fraction: float | None) -> None:
            if token is None:
                return
            pct = None if fraction is None else max(0, min(100, int(round(fraction * 100))))

            def send():
                self.work_done_progress.report(token, lsp.WorkDoneProgressReport(message=message, percentage=pct))

            loop.call_soon_threadsafe(send)

        self.jobs_running += 1
        fut = loop.run_in_executor(self.job_pool, lambda: run_job(module, function, args, kwargs, progress, cancel, timeout))
        try:
            return await asyncio.shield(fut)
        except asyncio.CancelledError:  # $/cancelRequest from the client
            cancel.set()
            try:
                await fut
            except BaseException:
                pass
            raise
        finally:
            self.jobs_running -= 1
            self.cancel_events.pop(request_id, None)
            if token is not None:
                msg = "cancelled" if cancel.is_set() else "done"
                self.work_done_progress.end(token, lsp.WorkDoneProgressEnd(message=msg))
                self.work_done_progress.tokens.pop(token, None)


def module_available(name: str, attr: str) -> bool:
    try:
        return hasattr(importlib.import_module(name), attr)
    except ImportError:
        return False
    except Exception:
        log.exception("importing %s failed", name)
        return False


def make_edit(uri: str, pos: Positions, edits: list[TextEdit]) -> lsp.WorkspaceEdit:
    return lsp.WorkspaceEdit(changes={uri: [lsp.TextEdit(pos.range((e.start, e.end)), e.new_text) for e in edits]})


def minimal_edit(old: str, new: str) -> TextEdit | None:
    """One edit turning old into new, touching only the changed middle."""
    if old == new:
        return None
    n = min(len(old), len(new))
    a = 0
    while a < n and old[a] == new[a]:
        a += 1
    b = 0
    while b < n - a and old[len(old) - 1 - b] == new[len(new) - 1 - b]:
        b += 1
    return TextEdit(a, len(old) - b, new[a:len(new) - b])
