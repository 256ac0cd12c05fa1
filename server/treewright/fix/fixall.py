"""Fix-all: apply the chosen fixes in rounds until none applies or the text stops changing.

Profiles choose which fixes run:
- ``safe`` (default): fixes that keep the author's intent (``Fix.safe``): renames
  to an obvious name, v3 -> v4 migration, missing root attributes, broken braces.
- ``paper``: BTGenBot's static analysis only: drop ports a node does not declare,
  drop unrecognized nodes, drop control nodes left empty (recursively) and fold
  fallbacks left with one child.
- ``aggressive``: ``safe`` first, then the ``paper`` removals for what is left
  (what the generator's repair loop uses).
A round never raises the error count: a round that would is retried fix by fix,
keeping only the fixes that do not.
"""
from __future__ import annotations

import bisect
from dataclasses import dataclass, field

from ..bt.palette import Palette
from ..bt.text import apply_edits
from ..check import Diagnostic, Fix, check_text, error_count

PAPER_KINDS = {"BT100": "remove", "BT030": "remove", "BT041": "remove", "BT047": "unwrap"}
PROFILES = ("safe", "paper", "aggressive")


@dataclass
class FixResult:
    text: str
    diagnostics: list[Diagnostic]
    applied: list[str] = field(default_factory=list)
    rounds: int = 0

    @property
    def errors(self) -> int:
        return error_count(self.diagnostics)


def _pick(d: Diagnostic, profile: str, only: set[str] | None) -> Fix | None:
    if only is not None and d.code not in only:
        return None
    if profile == "paper" or (profile == "aggressive" and not any(f.safe for f in d.fixes)):
        kind = PAPER_KINDS.get(d.code)
        for f in d.fixes:
            if f.kind == kind:
                return f
        return None
    for f in d.fixes:
        if f.safe:
            return f
    return None


def apply_fix(text: str, fix: Fix) -> str:
    return apply_edits(text, fix.edits)


def _apply_round(text: str, chosen: list[tuple[Diagnostic, Fix]]) -> tuple[str, list[str]]:
    """Apply, in text order, every chosen fix whose edits conflict with none taken before (the next
    round sees the rest again). Taken ranges are kept sorted, so a file with 20,000 fixes is a bisect
    per edit rather than a comparison with every other edit."""
    starts: list[int] = []  # taken ranges, disjoint, sorted by start
    ends: list[int] = []
    titles, edits = [], []
    for d, f in sorted(chosen, key=lambda df: min((e.start for e in df[1].edits), default=0)):
        spans = [(e.start, e.end) for e in f.edits]
        if any(_conflicts(starts, ends, s) for s in spans):
            continue
        for a0, a1 in spans:
            k = bisect.bisect_left(starts, a0)
            starts.insert(k, a0)
            ends.insert(k, a1)
        edits.extend(f.edits)
        titles.append(f"{d.code}: {f.title}")
    return (apply_edits(text, edits) if edits else text), titles


def _conflicts(starts: list[int], ends: list[int], span: tuple[int, int]) -> bool:
    """Does span conflict with a taken range? Edits conflict when their ranges intersect or start at the
    same point (their order would be arbitrary). Taken ranges are disjoint, so only the two neighbours
    of span's start can."""
    a0, a1 = span
    k = bisect.bisect_left(starts, a0)
    if k < len(starts) and _overlaps(span, (starts[k], ends[k])):
        return True
    return k > 0 and _overlaps(span, (starts[k - 1], ends[k - 1]))


def _overlaps(a, b) -> bool:
    return a[0] == b[0] or (a[0] < b[1] and b[0] < a[1])


def fix_all(text: str, palette: Palette | None = None, profile: str = "safe", only=None, max_rounds: int = 30,
            path: str | None = None) -> FixResult:
    if profile not in PROFILES:
        raise ValueError(f"unknown fix profile {profile!r} (choose from {', '.join(PROFILES)})")
    only_set = set(only) if only else None
    applied: list[str] = []
    def check(t):
        return check_text(t, palette, path=path)

    _doc, diags = check(text)
    rounds = 0
    for rounds in range(1, max_rounds + 1):
        errors = error_count(diags)
        chosen = [(d, f) for d in diags if (f := _pick(d, profile, only_set)) is not None]
        if not chosen:
            break
        new_text, titles = _apply_round(text, chosen)
        _doc, new_diags = check(new_text)
        if error_count(new_diags) > errors:
            # this round's fixes interact badly: go one at a time, keeping only what does not add errors
            new_text, titles, new_diags = _one_by_one(text, diags, chosen, check)
        if new_text == text:
            break
        text, diags = new_text, new_diags
        applied.extend(titles)
    return FixResult(text, diags, applied, rounds)


def _one_by_one(text, diags, chosen, check):
    """Apply the first fix that does not raise the error count (the next round finds the rest)."""
    errors = error_count(diags)
    for d, f in chosen:
        try:
            cand = apply_fix(text, f)
        except ValueError:
            continue
        _doc, cd = check(cand)
        if error_count(cd) <= errors and cand != text:
            return cand, [f"{d.code}: {f.title}"], cd
    return text, [], diags
