"""The Treewright language server: its state, and what its features share.

The features themselves (``lsp.features``, one module each, registered by ``lsp.handlers.create_server``)
turn LSP requests into calls of ``treewright.check`` / ``treewright.fix`` (diagnostics, fixes) and
``treewright.ide`` (completion, hover, outline, definitions, tree graph) and their results into LSP
types. Here: offsets <-> LSP positions, the per-document state, the palettes a document sees
(``lsp.palettes``), the thread pools, and long requests in worker processes with $/progress and
cancellation.
"""
from __future__ import annotations

import asyncio
import contextvars
import importlib
import logging
import threading
import uuid
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any

from lsprotocol import types as lsp
from pygls.lsp.server import LanguageServer

from .. import __version__
from .. import ide
from ..bt.document import is_bt_document
from ..bt.parse import MAX_BYTES
from ..bt.text import Span, TextEdit, TextIndex
from .hygiene import HygieneProtocol
from .jobs import run_job
from .palettes import Palettes

log = logging.getLogger("treewright.lsp")

SOURCE = "treewright"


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
        #: the palette each document sees (treewright.palettes, its task's palette)
        self.palettes = Palettes(self)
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
        palette = self.palettes.palette_for(uri, text)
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
