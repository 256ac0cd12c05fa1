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
import importlib
import logging
import os
import stat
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
from ..bt.palette import Palette
from ..bt.palette import resolve as resolve_palette
from ..bt.parse import MAX_BYTES
from ..bt.text import Span, TextEdit, TextIndex
from ..cancel import Cancelled, cancel_scope
from ..check import check_text
from ..check.diagnostic import Severity
from ..taskdir import set_search_path, task_palette
from .. import ide
from .jobs import JobError, run_job, set_idle
from .hygiene import HygieneProtocol
from .settings import DEFAULT_MODEL_IDLE_MIN, MAX_PALETTE_BYTES, btcpp_version, check_settings, expand_palette_globs

log = logging.getLogger("treewright.lsp")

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


#: the most findings published for one document; a last diagnostic says how many more there are
MAX_FINDINGS = 1000
#: the most quick fixes one textDocument/codeAction request answers
MAX_CODE_ACTIONS = 100
TOO_LARGE_CODE = "BT005"


def text_size(text: str) -> int:
    """The text's size in UTF-8 bytes as the checker counts them (characters where that decides as well)."""
    if len(text) > MAX_BYTES or len(text) * 4 <= MAX_BYTES:
        return len(text)
    return len(text.encode("utf-8", "surrogatepass"))


def too_large(text: str) -> bool:
    """Over the checker's limit (20 MB): no editor feature looks at such a text, diagnostics say why."""
    return text_size(text) > MAX_BYTES


@dataclass
class DocState:
    dirty: bool = False
    worker: asyncio.Task | None = None
    cancel: threading.Event | None = None  # the check in flight; set when a newer text supersedes it
    result_version: int | None = None
    result_text: str | None = None
    diagnostics: list = field(default_factory=list)  # core Diagnostics of result_version
    lsp_diagnostics: list = field(default_factory=list)
    extra: list = field(default_factory=list)  # e.g. simulation findings, until the next change
    published: bool = False
    include_files: frozenset = frozenset()  # the files the last check read for <include>
    snap: tuple | None = None  # (text, palette, ide.Snapshot) the editor features last used


#: the JSON-RPC id of the request being handled (each message runs in its own context)
REQUEST_ID: contextvars.ContextVar = contextvars.ContextVar("treewright_request_id", default=None)


class TreewrightProtocol(HygieneProtocol):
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
        self.setting_problems: list[str] = []  # wrong-typed settings (they are ignored): said in every document
        self.docs: dict[str, DocState] = {}
        # Checks run in threads; one document never has two in flight, and several threads let the other
        # documents go on while one takes long (a huge file, a slow file system).
        self.check_pool = ThreadPoolExecutor(max_workers=4, thread_name_prefix="treewright-check")
        # outline, hover, completion, definition, tree graph, code actions: off the event loop
        self.feature_pool = ThreadPoolExecutor(max_workers=2, thread_name_prefix="treewright-feature")
        self.job_pool = ThreadPoolExecutor(max_workers=2, thread_name_prefix="treewright-job")
        self._lock = threading.Lock()  # the two caches below: read and filled from check and feature threads
        self._palettes: dict[tuple, tuple[Palette, list[str]]] = {}
        #: workspace folder -> (palette files, notes): treewright.palettes expanded once per settings change or
        #: file event, never per check
        self._palette_sets: dict[str, tuple[list[str], list[str]]] = {}
        self._palette_gen = 0  # bumped when the settings change: an expansion of older settings is not kept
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
        if st.cancel is not None:
            st.cancel.set()  # the check in flight is of an older text: stop it, check the newest instead
        if st.worker is None or st.worker.done():
            st.worker = asyncio.ensure_future(self._diagnose_loop(uri, st))

    def close(self, uri: str) -> DocState | None:
        st = self.docs.pop(uri, None)
        if st is not None:
            if st.cancel is not None:
                st.cancel.set()
            if st.worker is not None and not st.worker.done():
                st.worker.cancel()
        return st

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
            version, text = None, ""
            try:
                doc = self.workspace.get_text_document(uri)
                version, text = doc.version, doc.source
                if not self.is_ours(uri, text):
                    if st.published:
                        self.text_document_publish_diagnostics(lsp.PublishDiagnosticsParams(uri, [], version))
                        st.published = False
                    st.result_version, st.result_text, st.diagnostics, st.lsp_diagnostics = version, text, [], []
                    continue
                cancel = st.cancel = threading.Event()
                try:
                    core, diags, includes = await loop.run_in_executor(
                        self.check_pool, self._check, uri, text, doc.position_codec, cancel)
                finally:
                    if st.cancel is cancel:
                        st.cancel = None
            except Cancelled:
                st.dirty = True  # superseded by a newer text (schedule set dirty too): check that one
                continue
            except asyncio.CancelledError:
                raise
            except Exception as e:  # a bug in a rule, a hostile file: say so in this file, go on with the others
                log.exception("check of %s failed", uri)
                core, diags, includes = [], [lsp.Diagnostic(
                    lsp.Range(lsp.Position(0, 0), lsp.Position(0, 0)),
                    f"Treewright could not check this file: {type(e).__name__}: {e}",
                    lsp.DiagnosticSeverity.Error, source=SOURCE, code="internal")], frozenset()
            if self.docs.get(uri) is not st:
                return
            cur = self.workspace.get_text_document(uri)
            if cur.version != version:
                st.dirty = True  # stale: never publish it; check the newer text
                continue
            st.result_version, st.result_text, st.diagnostics, st.lsp_diagnostics = version, text, core, diags
            st.include_files = includes
            try:
                self.publish(uri, st)
            except Exception:
                log.exception("publishing diagnostics of %s failed", uri)

    def publish(self, uri: str, st: DocState) -> None:
        self.text_document_publish_diagnostics(
            lsp.PublishDiagnosticsParams(uri, list(st.lsp_diagnostics) + list(st.extra), st.result_version))
        st.published = True

    def _note(self, message: str, code: str, severity=lsp.DiagnosticSeverity.Warning) -> lsp.Diagnostic:
        return lsp.Diagnostic(lsp.Range(lsp.Position(0, 0), lsp.Position(0, 0)), message, severity,
                              code=code, source=SOURCE)

    def _check(self, uri: str, text: str, codec=None, cancel: threading.Event | None = None):
        """(core diagnostics, LSP diagnostics, included files) of text; runs in a check thread. At most
        MAX_FINDINGS are converted; a file over the size limit gets its one BT005 and nothing else."""
        path = to_fs_path(uri) if uri.startswith("file:") else None  # resolves <include path=...> like the CLI
        if too_large(text):
            _, core = check_text(text)  # the parser refuses it at once: one BT005, at the start
            return core, [self._note(d.message, d.code, _SEVERITY.get(d.severity, lsp.DiagnosticSeverity.Error))
                          for d in core], frozenset()
        palette, palette_notes = self.palette_and_notes(uri, text)
        with cancel_scope(cancel):
            doc, core = check_text(text, palette, path=path)
        if codec is None:
            codec = self.workspace.get_text_document(uri).position_codec
        pos = Positions(text, codec, doc.parsed.index)
        out = []
        for k, d in enumerate(core[:MAX_FINDINGS]):
            out.append(lsp.Diagnostic(
                range=pos.range(d.span), message=d.message, severity=_SEVERITY.get(d.severity, lsp.DiagnosticSeverity.Error),
                code=d.code, source=SOURCE, data={"index": k, "fixes": len(d.fixes)},
            ))
        if len(core) > MAX_FINDINGS:
            rest = core[MAX_FINDINGS:]
            errors = sum(1 for d in rest if d.severity == Severity.ERROR)
            out.append(lsp.Diagnostic(
                range=pos.range(Span(rest[0].span.start, rest[0].span.start)),
                message=f"{len(rest)} more findings not shown ({errors} of them errors): Treewright shows the first "
                        f"{MAX_FINDINGS} of a file's {len(core)}; run `treewright check` for all of them.",
                severity=lsp.DiagnosticSeverity.Information, code="truncated", source=SOURCE))
        out.extend(self._note(msg, "palette") for msg in palette_notes)
        out.extend(self._note(msg, "setting") for msg in self.setting_problems)
        return core, out, frozenset(doc.include_files)

    async def current_result(self, uri: str):
        """Core diagnostics of the document's current text (checked now if the last result is older)."""
        doc = self.workspace.get_text_document(uri)
        st = self.docs.setdefault(uri, DocState())
        if st.result_version == doc.version and st.result_text == doc.source:
            return doc.source, st.diagnostics
        text = doc.source
        core, _, _ = await asyncio.get_running_loop().run_in_executor(
            self.check_pool, self._check, uri, text, doc.position_codec, None)
        return text, core

    # ---- editor features -------------------------------------------------------------------------
    def open_text(self, uri: str):
        """(text, version, position codec) of an open BT document within the size limit, else None: editor
        features answer nothing for other XML, for files not open (never read from disk here) and for texts
        over the limit (their one diagnostic says why)."""
        doc = self.workspace.text_documents.get(uri) if isinstance(uri, str) else None
        if doc is None:
            return None
        text = doc.source
        if too_large(text) or not self.is_ours(uri, text):
            return None
        return text, doc.version, doc.position_codec

    def is_open_but_too_large(self, uri: str) -> bool:
        doc = self.workspace.text_documents.get(uri) if isinstance(uri, str) else None
        return doc is not None and too_large(doc.source) and self.is_ours(uri, doc.source)

    def snapshot_of(self, uri: str, text: str):
        """The editor features' ide.Snapshot of text (its palette too), made once per text and palette;
        runs in a feature thread."""
        palette = self.palette_for(uri, text)
        st = self.docs.get(uri)
        hit = st.snap if st is not None else None
        if hit is not None and hit[0] is text and hit[1] is palette:
            return hit[2]
        snap = ide.Snapshot(text, palette)
        if st is not None:
            st.snap = (text, palette, snap)
        return snap

    async def in_thread(self, fn, *args):
        """fn(*args) in a feature thread: the event loop keeps reading messages meanwhile."""
        return await asyncio.get_running_loop().run_in_executor(self.feature_pool, fn, *args)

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

    def _palette_base(self, uri: str) -> str:
        return self.folder_for(uri) or (os.path.dirname(to_fs_path(uri) or "") or os.getcwd())

    def _expand(self, base: str) -> tuple[list[str], list[str]]:
        return expand_palette_globs(list(self.settings.get("palettes") or []), base)

    def palette_set(self, uri: str) -> tuple[list[str], list[str]]:
        """(files, notes) of treewright.palettes for uri's workspace folder: expanded when the settings or the
        files change (refresh_palette_sets), here only for a folder not seen before."""
        base = self._palette_base(uri)
        with self._lock:
            hit = self._palette_sets.get(base)
            gen = self._palette_gen
        if hit is None:
            hit = self._expand(base)
            with self._lock:
                if gen == self._palette_gen:
                    self._palette_sets.setdefault(base, hit)
        return hit

    def palette_files(self, uri: str) -> list[str]:
        return list(self.palette_set(uri)[0])

    async def refresh_palette_sets(self) -> bool:
        """Expand treewright.palettes again for every workspace folder (in a thread, bounded in time and count);
        True when some folder's files changed."""
        bases = {to_fs_path(f.uri) for f in self.workspace.folders.values()} - {None, ""}
        if self.workspace.root_path:
            bases.add(self.workspace.root_path)
        with self._lock:
            bases |= set(self._palette_sets)
            old = dict(self._palette_sets)
            gen = self._palette_gen
        new = {}
        for base in sorted(bases):  # the default executor: not behind editor features or checks
            new[base] = await asyncio.get_running_loop().run_in_executor(None, self._expand, base)
        with self._lock:
            if gen != self._palette_gen:
                return False  # the settings changed meanwhile: their own refresh counts
            self._palette_sets = new
        return any(old.get(b, ([], []))[0] != v[0] for b, v in new.items())

    def palette_for(self, uri: str, text: str) -> Palette:
        """The palette a document sees (treewright.palettes, its task's palette); see palette_and_notes."""
        return self.palette_and_notes(uri, text)[0]

    def palette_and_notes(self, uri: str, text: str) -> tuple[Palette, list[str]]:
        """(the palette a document sees: treewright.palettes and its task's palette; its problems, one note
        each), made once per set of file versions (bt.palette.resolve). Never raises: a file that cannot be
        used is one of the notes."""
        files, notes = self.palette_set(uri)
        files = list(files)
        task = ide.task_comment(text)
        if task:
            try:
                tp = task_palette(task)
                if tp.is_file():
                    files.append(str(tp))
            except Exception:  # an unknown task is the task comment's business, not the palette's
                pass
        key, total, skipped = [], 0, []
        for f in files:
            try:
                st = os.stat(f)
                size = st.st_size if stat.S_ISREG(st.st_mode) else 0
                if total + size > MAX_PALETTE_BYTES:
                    skipped.append(f)
                    continue
                total += size
                key.append((f, st.st_mtime_ns, st.st_size, st.st_ino))
            except OSError:
                key.append((f, None))
        key.append(tuple(notes))
        version = btcpp_version(self.settings)
        key.append(version)
        key = tuple(key)
        with self._lock:
            hit = self._palettes.get(key)
        if hit is not None:
            return hit
        errors = list(notes)
        if skipped:
            errors.append(f"Palette files over {MAX_PALETTE_BYTES // 2 ** 20} MB in all: {len(skipped)} not loaded "
                          f"({', '.join(os.path.basename(s) for s in skipped[:3])}{', ...' if len(skipped) > 3 else ''}).")
        pal, warnings = resolve_palette([item[0] for item in key[:-2]], "4", version, strict=False)
        errors.extend(w[:1].upper() + w[1:] for w in warnings)  # "Palette not loaded: ...", "Palette FILE: ..."
        with self._lock:
            if len(self._palettes) > 32:
                self._palettes.clear()
            self._palettes[key] = (pal, errors)
        return pal, errors

    async def load_settings(self, initial: Any = None) -> None:
        """Take the settings (initial ones from initializationOptions or a didChangeConfiguration, then
        workspace/configuration), check their types, expand treewright.palettes, and say what was wrong."""
        raw = initial
        if initial is not None:  # usable at once, by checks of documents opened meanwhile
            self.settings, _ = check_settings(initial)
        caps = self.client_capabilities
        if caps and caps.workspace and caps.workspace.configuration:
            try:
                res = await asyncio.wait_for(self.workspace_configuration_async(
                    lsp.ConfigurationParams(items=[lsp.ConfigurationItem(section="treewright")])), 10)
                if res and res[0] is not None:
                    raw = res[0]
            except Exception as e:
                log.warning("workspace/configuration failed: %s", e)
        if raw is not None:
            self.settings, problems = check_settings(raw)
        else:
            problems = []
        if problems and problems != self.setting_problems:
            try:
                self.window_show_message(lsp.ShowMessageParams(
                    lsp.MessageType.Warning, "Treewright: " + " ".join(problems)))
            except Exception:
                log.exception("window/showMessage failed")
        self.setting_problems = problems
        try:  # the generation worker keeps its model loaded this long between requests
            set_idle("generate_job", 60.0 * float(self.settings.get("modelIdleMinutes", DEFAULT_MODEL_IDLE_MIN)))
        except Exception:
            log.exception("treewright.modelIdleMinutes not applied")
        try:
            self.apply_task_folders()
        except Exception:
            log.exception("treewright.tasks not applied")
        with self._lock:
            self._palette_sets.clear()
            self._palettes.clear()
            self._palette_gen += 1
        try:
            await self.refresh_palette_sets()
        except Exception:  # checks expand lazily then, with the same bounds
            log.exception("expanding treewright.palettes failed")

    def task_folders(self) -> list[str]:
        """The setting treewright.tasks: folders of tasks (each holding <id>/task.json), relative ones
        taken relative to the workspace folder."""
        folders = self.settings.get("tasks") or []
        if isinstance(folders, str):
            folders = [folders]
        if not isinstance(folders, list):
            return []
        base = self.workspace.root_path or os.getcwd()
        return [os.path.join(base, os.path.expanduser(f)) for f in folders if isinstance(f, str) and f.strip()]

    def apply_task_folders(self) -> None:
        set_search_path(self.task_folders())

    def recheck_all(self) -> None:
        for uri in list(self.docs):
            if uri in self.workspace.text_documents:
                self.schedule(uri)

    async def files_changed(self, changes: list[lsp.FileEvent]) -> None:
        """workspace/didChangeWatchedFiles: expand treewright.palettes again when files come or go, and check
        again the documents that see a changed file (as a palette or an <include>)."""
        paths = set()
        for c in changes:
            p = to_fs_path(c.uri) if c.uri.startswith("file:") else None
            if p:
                paths.add(os.path.realpath(p))
                paths.add(p)
        come_or_go = any(c.type in (lsp.FileChangeType.Created, lsp.FileChangeType.Deleted) for c in changes)
        changed_set = await self.refresh_palette_sets() if come_or_go else False
        with self._lock:
            palettes = {os.path.realpath(f) for files, _ in self._palette_sets.values() for f in files}
        if changed_set or paths & palettes:
            self.recheck_all()
            return
        for uri, st in list(self.docs.items()):
            if uri in self.workspace.text_documents and paths & st.include_files:
                self.schedule(uri)

    async def register_file_watchers(self) -> None:
        """Ask the client to send workspace/didChangeWatchedFiles for XML files (palettes, included files)."""
        caps = self.client_capabilities
        dyn = caps and caps.workspace and caps.workspace.did_change_watched_files and \
            caps.workspace.did_change_watched_files.dynamic_registration
        if not dyn:
            return
        try:
            await asyncio.wait_for(self.client_register_capability_async(lsp.RegistrationParams([lsp.Registration(
                id="treewright-watch-xml", method=lsp.WORKSPACE_DID_CHANGE_WATCHED_FILES,
                register_options=lsp.DidChangeWatchedFilesRegistrationOptions(
                    watchers=[lsp.FileSystemWatcher(glob_pattern="**/*.xml")]))])), 10)
        except Exception as e:
            log.warning("file watching not available: %s", e)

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
