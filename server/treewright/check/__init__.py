"""The validator: every problem BehaviorTree.CPP would raise (at load, instantiation or tick time), reported at load.

Codes (stable; search them in README): BT00x the XML itself, BT01x root and format,
BT02x trees and models, BT03x node names, BT04x child counts, BT1xx ports and
blackboard, BT2xx names, BT3xx SubTrees.
"""
from __future__ import annotations

from ..bt.document import Document
from ..bt.palette import Palette
from ..bt.project import Project, project_for
from ..bt.parse import ParsedXml
from ..bt.text import Span, TextEdit
from ..bt.verify import FixVerifier
from ..cancel import checkpoint
from . import flow, names, nodes, size, structure
from .context import CheckContext
from .diagnostic import Diagnostic, Fix, Severity

__all__ = ["check_text", "check_source", "check_document", "Diagnostic", "Fix", "Severity", "error_count"]


def check_document(doc: Document) -> list[Diagnostic]:
    ctx = CheckContext(doc)
    if doc.root is None:
        p = doc.parsed.problem
        ctx.report(p.code, Severity.ERROR, p.message, p.span)
        return ctx.diagnostics
    for t in doc.parsed.tolerated:  # what tinyxml2 accepts and XML does not (BT007)
        ctx.report(t.code, Severity.WARNING, t.message, t.span, _tolerated_fixes(doc.text, t.span))
    if structure.check_root(ctx):
        names.check_models(ctx)
        collected = nodes.check_nodes(ctx)
        flow.check_cycles(ctx, collected)
        size.check_size(ctx)
        flow.check_blackboard(ctx, collected)
    ctx.diagnostics.sort(key=lambda d: (d.span.start, d.code))
    drop_unparsable(doc.parsed, ctx.diagnostics)  # offer no fix whose result does not parse
    return ctx.diagnostics


def drop_unparsable(parsed: ParsedXml, diagnostics: list[Diagnostic], full_parse_below: int | None = None) -> None:
    """Remove, in place, every fix whose result would not parse (treewright.bt.verify)."""
    if parsed.root is None or not any(d.fixes for d in diagnostics):
        return
    v = FixVerifier(parsed, full_parse_below)
    for k, d in enumerate(diagnostics):
        if d.fixes:
            d.fixes = [f for f in d.fixes if v.ok(f.edits)]
        if k & 1023 == 0:
            checkpoint()  # a newer text superseded this check: stop here too


def _tolerated_fixes(text: str, span) -> list[Fix]:
    got = text[span.start:span.end]
    if got == "<":
        return [Fix("Write &lt;", [TextEdit(span.start, span.end, "&lt;")], True, "format")]
    if got and set(got) == {"&"}:
        return [Fix(f"Write {'&amp;' * len(got)}", [TextEdit(span.start, span.end, "&amp;" * len(got))], True, "format")]
    if got.startswith("&") and got.endswith(";"):
        return [Fix(f"Write &amp;{got[1:]}", [TextEdit(span.start, span.start + 1, "&amp;")], True, "format")]
    return [Fix("Remove it", [TextEdit(span.start, span.end, "")], True, "remove")]


def check_text(text: str, palette: Palette | None = None, path: str | None = None,
               project: Project | None = None) -> tuple[Document, list[Diagnostic]]:
    """Check a document; path (when the text is a file) resolves <include path="..."/> relative to it.
    project: the trees registered beside it (files checked together); without one, the project of a
    treewright.toml in the file's folder or above, if any."""
    if project is None and path:
        project = project_for(path)
    doc = Document(text, palette, path=path, project=project)
    return doc, check_document(doc)


def check_source(source, palette: Palette | None = None, path: str | None = None,
                 project: Project | None = None) -> tuple[Document, list[Diagnostic]]:
    """Check a file as read by treewright.bt.source: check_text, plus BT003 when BehaviorTree.CPP cannot
    read the file's encoding, and BT001 (at the name) when its XML declaration names an encoding the file
    cannot be read in."""
    doc, diags = check_text(source.text, palette, path=path, project=project)
    if source.problem:
        diags.insert(0, Diagnostic("BT003", Severity.ERROR, source.problem, Span(0, 0)))
    declared = source.declared
    if declared:
        start, end = source.declared_span or (0, 0)
        fixes = [Fix('Declare encoding="UTF-8"', [TextEdit(start, end, "UTF-8")], kind="format")] if end > start else []
        diags.insert(0, Diagnostic("BT001", Severity.ERROR, declared, Span(start, end), fixes))
    return doc, diags


def error_count(diagnostics: list[Diagnostic]) -> int:
    return sum(1 for d in diagnostics if d.severity == Severity.ERROR)
