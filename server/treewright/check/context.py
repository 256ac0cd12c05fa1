"""State shared by the rules while one document is checked."""
from __future__ import annotations

import difflib

from ..bt.document import Document
from ..bt.text import Span
from ..cancel import checkpoint
from .diagnostic import Diagnostic, Fix, Severity


class CheckContext:
    def __init__(self, doc: Document):
        self.doc = doc
        self.parsed = doc.parsed
        self.palette = doc.palette
        self.diagnostics: list[Diagnostic] = []
        self._suggestions: dict[tuple[str, int], list[str]] = {}
        self._confident: dict[tuple[str, str], bool] = {}
        #: per (node model, attribute names): what the port rules must look at (nodes.py)
        self.plans: dict = {}

    # -- reporting ---------------------------------------------------------
    def report(self, code: str, severity: Severity, message: str, span: Span, fixes: list[Fix] | None = None):
        checkpoint()  # a check superseded by a newer text stops here (treewright.cancel.cancel_scope)
        d = Diagnostic(code, severity, message, span, fixes or [])
        self.diagnostics.append(d)
        return d

    def suggest(self, name: str, candidates) -> list[str]:
        """suggest(), memoised per document (big files repeat the same unknown names)."""
        key = (name, id(candidates))
        hit = self._suggestions.get(key)
        if hit is None:
            hit = self._suggestions[key] = suggest(name, candidates)
        return hit

    def confident(self, name: str, suggestion: str) -> bool:
        key = (name, suggestion)
        hit = self._confident.get(key)
        if hit is None:
            hit = self._confident[key] = confident(name, suggestion)
        return hit

    # -- ranges ------------------------------------------------------------
    def name_span(self, el) -> Span:
        return self.parsed.name_span(el)

    def start_tag_span(self, el) -> Span:
        p = self.parsed.pos(el)
        return p.start_tag if p else Span(0, 0)

    def attr_value_span(self, el, name: str) -> Span:
        a = self.parsed.attr_pos(el, name)
        if a is None:
            return self.name_span(el)
        return a.value_span if a.value_span.end > a.value_span.start else a.span

    def attr_name_span(self, el, name: str) -> Span:
        a = self.parsed.attr_pos(el, name)
        return a.name_span if a else self.name_span(el)

    def attr_span(self, el, name: str) -> Span:
        a = self.parsed.attr_pos(el, name)
        return a.span if a else self.name_span(el)

    def line_of(self, el) -> int:
        return self.parsed.index.position(self.name_span(el).start)[0] + 1


def suggest(name: str, candidates, n: int = 3, cutoff: float = 0.6) -> list[str]:
    """Closest names, exact case-insensitive matches first."""
    cands = list(candidates)
    low = name.lower()
    exact = [c for c in cands if c.lower() == low and c != name]
    if exact:
        return exact[:n]
    lowered = {c.lower(): c for c in cands}
    close = difflib.get_close_matches(low, list(lowered), n=n, cutoff=cutoff)
    return [lowered[c] for c in close if lowered[c] != name]


def confident(name: str, suggestion: str) -> bool:
    """Is renaming name -> suggestion safe enough for fix-all?"""
    if name.lower() == suggestion.lower():
        return True
    return difflib.SequenceMatcher(None, name.lower(), suggestion.lower()).ratio() >= 0.85


def did_you_mean(options: list[str]) -> str:
    if not options:
        return ""
    if len(options) == 1:
        return f" Did you mean {options[0]}?"
    return " Did you mean " + ", ".join(options[:-1]) + f" or {options[-1]}?"
