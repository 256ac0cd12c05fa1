"""Diagnostics: document sync in, textDocument/publishDiagnostics out (``check.check_text``).

Every open/change marks the document dirty; one worker per document checks the newest text in a thread
(never more than one check of a document at a time; changes that arrive meanwhile coalesce into the next
check) and publishes only if the document is still at the version it checked, so a stale result never
lands over a newer text.
"""
from __future__ import annotations

import asyncio
import logging
import threading

from lsprotocol import types as lsp
from pygls.uris import to_fs_path

from ...bt.text import Span
from ...cancel import Cancelled, cancel_scope
from ...check import check_text
from ...check.diagnostic import Severity
from ..server import SOURCE, DocState, Positions, TreewrightServer, too_large

log = logging.getLogger("treewright.lsp")

_SEVERITY = {
    Severity.ERROR: lsp.DiagnosticSeverity.Error,
    Severity.WARNING: lsp.DiagnosticSeverity.Warning,
    Severity.INFORMATION: lsp.DiagnosticSeverity.Information,
    Severity.HINT: lsp.DiagnosticSeverity.Hint,
}

#: the most findings published for one document; a last diagnostic says how many more there are
MAX_FINDINGS = 1000


def schedule(ls: TreewrightServer, uri: str) -> None:
    st = ls.docs.setdefault(uri, DocState())
    st.dirty = True
    st.extra = []
    if st.cancel is not None:
        st.cancel.set()  # the check in flight is of an older text: stop it, check the newest instead
    if st.worker is None or st.worker.done():
        st.worker = asyncio.ensure_future(_diagnose_loop(ls, uri, st))


def recheck_all(ls: TreewrightServer) -> None:
    for uri in list(ls.docs):
        if uri in ls.workspace.text_documents:
            schedule(ls, uri)


def close(ls: TreewrightServer, uri: str) -> DocState | None:
    st = ls.docs.pop(uri, None)
    if st is not None:
        if st.cancel is not None:
            st.cancel.set()
        if st.worker is not None and not st.worker.done():
            st.worker.cancel()
    return st


async def _diagnose_loop(ls: TreewrightServer, uri: str, st: DocState) -> None:
    loop = asyncio.get_running_loop()
    while st.dirty:
        st.dirty = False
        # let edits already on the wire arrive, then take them all at once (debounce 0 by default:
        # with one check in flight per document, edits that arrive meanwhile coalesce anyway)
        await asyncio.sleep(ls.debounce)
        st.dirty = False
        if ls.docs.get(uri) is not st:
            return  # closed
        version, text = None, ""
        try:
            doc = ls.workspace.get_text_document(uri)
            version, text = doc.version, doc.source
            if not ls.is_ours(uri, text):
                if st.published:
                    ls.text_document_publish_diagnostics(lsp.PublishDiagnosticsParams(uri, [], version))
                    st.published = False
                st.result_version, st.result_text, st.diagnostics, st.lsp_diagnostics = version, text, [], []
                continue
            cancel = st.cancel = threading.Event()
            try:
                core, diags, includes = await loop.run_in_executor(
                    ls.check_pool, check, ls, uri, text, doc.position_codec, cancel)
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
        if ls.docs.get(uri) is not st:
            return
        cur = ls.workspace.get_text_document(uri)
        if cur.version != version:
            st.dirty = True  # stale: never publish it; check the newer text
            continue
        st.result_version, st.result_text, st.diagnostics, st.lsp_diagnostics = version, text, core, diags
        st.include_files = includes
        try:
            publish(ls, uri, st)
        except Exception:
            log.exception("publishing diagnostics of %s failed", uri)


def publish(ls: TreewrightServer, uri: str, st: DocState) -> None:
    ls.text_document_publish_diagnostics(
        lsp.PublishDiagnosticsParams(uri, list(st.lsp_diagnostics) + list(st.extra), st.result_version))
    st.published = True


def _note(message: str, code: str, severity=lsp.DiagnosticSeverity.Warning) -> lsp.Diagnostic:
    return lsp.Diagnostic(lsp.Range(lsp.Position(0, 0), lsp.Position(0, 0)), message, severity,
                          code=code, source=SOURCE)


def check(ls: TreewrightServer, uri: str, text: str, codec=None, cancel: threading.Event | None = None):
    """(core diagnostics, LSP diagnostics, included files) of text; runs in a check thread. At most
    MAX_FINDINGS are converted; a file over the size limit gets its one BT005 and nothing else."""
    path = to_fs_path(uri) if uri.startswith("file:") else None  # resolves <include path=...> like the CLI
    if too_large(text):
        _, core = check_text(text)  # the parser refuses it at once: one BT005, at the start
        return core, [_note(d.message, d.code, _SEVERITY.get(d.severity, lsp.DiagnosticSeverity.Error))
                      for d in core], frozenset()
    palette, palette_notes = ls.palettes.palette_and_notes(uri, text)
    with cancel_scope(cancel):
        doc, core = check_text(text, palette, path=path)
    if codec is None:
        codec = ls.workspace.get_text_document(uri).position_codec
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
    out.extend(_note(msg, "palette") for msg in palette_notes)
    out.extend(_note(msg, "setting") for msg in ls.setting_problems)
    return core, out, frozenset(doc.include_files)


async def current_result(ls: TreewrightServer, uri: str):
    """Core diagnostics of the document's current text (checked now if the last result is older)."""
    doc = ls.workspace.get_text_document(uri)
    st = ls.docs.setdefault(uri, DocState())
    if st.result_version == doc.version and st.result_text == doc.source:
        return doc.source, st.diagnostics
    text = doc.source
    core, _, _ = await asyncio.get_running_loop().run_in_executor(
        ls.check_pool, check, ls, uri, text, doc.position_codec, None)
    return text, core


# ---- handlers ----------------------------------------------------------------------------------------

def did_open(ls: TreewrightServer, params: lsp.DidOpenTextDocumentParams):
    schedule(ls, params.text_document.uri)


def did_change(ls: TreewrightServer, params: lsp.DidChangeTextDocumentParams):
    schedule(ls, params.text_document.uri)


def did_close(ls: TreewrightServer, params: lsp.DidCloseTextDocumentParams):
    uri = params.text_document.uri
    st = close(ls, uri)
    if st is not None and st.published:
        ls.text_document_publish_diagnostics(lsp.PublishDiagnosticsParams(uri, []))


def register(server: TreewrightServer) -> None:
    server.feature(lsp.TEXT_DOCUMENT_DID_OPEN)(did_open)
    server.feature(lsp.TEXT_DOCUMENT_DID_CHANGE)(did_change)
    server.feature(lsp.TEXT_DOCUMENT_DID_CLOSE)(did_close)
