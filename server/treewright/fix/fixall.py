"""Fix-all: apply the chosen fixes in rounds until none applies or the text stops changing.

Profiles choose which fixes run:
- ``safe`` (default): fixes that keep the author's intent (``Fix.safe``): renames
  to an obvious name, v3 -> v4 migration, missing root attributes, broken braces.
- ``paper``: BTGenBot's static analysis only: drop ports a node does not declare,
  drop unrecognized nodes, drop control nodes left empty (recursively) and fold
  fallbacks left with one child.
- ``aggressive``: ``safe`` first, then the ``paper`` removals for what is left
  (what the generator's repair loop uses).
A round never makes the file worse: never raises the error count, and never leaves a file that
parsed one that does not (a parse error is worse than any number of findings, though it is
reported as one BT001). When applying all its fixes would, the fixes that the new errors follow
are set aside (and not offered again) and the rest applied; only if that cannot tell are a few
fixes tried one by one.
"""
from __future__ import annotations

import bisect
from dataclasses import dataclass, field

from ..bt.palette import Palette
from ..bt.text import apply_edits
from ..check import Diagnostic, Fix, Severity, check_text, error_count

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


def _apply_round(text: str, chosen: list[tuple[Diagnostic, Fix]]) -> tuple[str, list[tuple[Diagnostic, Fix]]]:
    """Apply, in text order, every chosen fix whose edits conflict with none taken before (the next
    round sees the rest again); returns the new text and the fixes taken. Taken ranges are kept
    sorted, so a file with 20,000 fixes is a bisect per edit rather than a comparison with every other."""
    starts: list[int] = []  # taken ranges, disjoint, sorted by start
    ends: list[int] = []
    taken, edits = [], []
    for d, f in sorted(chosen, key=lambda df: min((e.start for e in df[1].edits), default=0)):
        spans = [(e.start, e.end) for e in f.edits]
        if any(_conflicts(starts, ends, s) for s in spans):
            continue
        for a0, a1 in spans:
            k = bisect.bisect_left(starts, a0)
            starts.insert(k, a0)
            ends.insert(k, a1)
        edits.extend(f.edits)
        taken.append((d, f))
    return (apply_edits(text, edits) if edits else text), taken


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
    """Apply the profile's fixes in rounds. A round applies every fix that conflicts with no other; if that
    raises the error count, the fixes near the new errors are set aside (judged in one more check), and
    only if that fails are fixes tried one by one, a few at the most. Fixes set aside are not offered
    again, so the number of checks stays a few per round whatever the number of fixes."""
    if profile not in PROFILES:
        raise ValueError(f"unknown fix profile {profile!r} (choose from {', '.join(PROFILES)})")
    only_set = set(only) if only else None
    applied: list[str] = []

    def check(t):
        doc, found = check_text(t, palette, path=path)
        return _Checked(found, doc.root is None)

    diags = check(text)
    rejected: set[tuple[str, str, int]] = set()  # fixes that raised the error count, keyed in the current text
    rounds = 0
    for rounds in range(1, max_rounds + 1):
        errors = _badness(diags)
        chosen = [(d, f) for d in diags if (f := _pick(d, profile, only_set)) is not None and _key(d, f) not in rejected]
        if not chosen:
            break
        new_text, taken = _apply_round(text, chosen)
        new_diags = check(new_text)
        if _badness(new_diags) > errors:
            new_text, taken, new_diags, bad = _without_blamed(text, diags, new_diags, taken, check)
            if bad is None:
                new_text, taken, new_diags, bad = _one_by_one(text, diags, chosen, check)
            rejected |= bad
            if new_text == text and not taken and bad:
                continue  # every fix taken was set aside: the next round offers the ones not taken
        if new_text == text:
            break
        if rejected:
            shift = _shifter([e for _d, f in taken for e in f.edits])
            rejected = {(c, t, shift(s)) for c, t, s in rejected}
        text, diags = new_text, new_diags
        applied.extend(f"{d.code}: {f.title}" for d, f in taken)
    return FixResult(text, list(diags), applied, rounds)


class _Checked(list):
    """A check's diagnostics, and whether the text failed to parse."""

    def __init__(self, diagnostics, unparsable: bool):
        super().__init__(diagnostics)
        self.unparsable = unparsable


def _badness(diags) -> tuple[int, int]:
    """How bad a checked text is: a text that does not parse is worse than any that does."""
    return (1 if getattr(diags, "unparsable", False) else 0, error_count(diags))


def _key(d: Diagnostic, f: Fix) -> tuple[str, str, int]:
    return d.code, f.title, min((e.start for e in f.edits), default=0)


def _shifter(edits):
    """offset in the text before edits -> offset after them (edits are disjoint)."""
    es = sorted(edits, key=lambda e: (e.start, e.end))
    ends = [e.end for e in es]
    prefix = [0]
    for e in es:
        prefix.append(prefix[-1] + len(e.new_text) - (e.end - e.start))
    return lambda offset: offset + prefix[bisect.bisect_right(ends, offset)]


def _without_blamed(text, diags, new_diags, taken, check):
    """After a round raised the error count: blame each error on the fix whose edit precedes it most
    closely (before and after the round), set aside the fixes with more errors after than before, and
    apply the rest if that keeps the count. Returns (text, taken, diagnostics, set aside) or, when it
    cannot tell, (text, [], diags, None)."""
    edits = sorted((e.start, e.end, len(e.new_text), k) for k, (_d, f) in enumerate(taken) for e in f.edits)
    old_starts = [s for s, _e, _n, _k in edits]
    new_starts, delta = [], 0
    for s, e, n, _k in edits:
        new_starts.append(s + delta)
        delta += n - (e - s)
    owners = [k for *_x, k in edits]

    def blame(starts, found):
        counts: dict[int, int] = {}
        for d in found:
            if d.severity == Severity.ERROR:
                j = bisect.bisect_right(starts, d.span.start) - 1
                k = owners[j] if j >= 0 else -1
                counts[k] = counts.get(k, 0) + 1
        return counts

    before, after = blame(old_starts, diags), blame(new_starts, new_diags)
    bad = {k for k in range(len(taken)) if after.get(k, 0) > before.get(k, 0)}
    good = [df for k, df in enumerate(taken) if k not in bad]
    if not bad or after.get(-1, 0) > before.get(-1, 0):  # new errors before every fix: cannot tell
        return text, [], diags, None
    if not good:
        return text, [], diags, {_key(*df) for df in taken}
    cand = apply_edits(text, [e for _d, f in good for e in f.edits])
    cand_diags = check(cand)
    if _badness(cand_diags) > _badness(diags):
        return text, [], diags, None
    return cand, good, cand_diags, {_key(*taken[k]) for k in bad}


def _one_by_one(text, diags, chosen, check, limit: int = 8):
    """Apply the first fix that does not raise the error count (the next round finds the rest), trying
    `limit` fixes at the most; those that raised it are set aside."""
    errors = _badness(diags)
    bad = set()
    for d, f in chosen[:limit]:
        try:
            cand = apply_fix(text, f)
        except ValueError:
            bad.add(_key(d, f))
            continue
        cd = check(cand)
        if _badness(cd) <= errors and cand != text:
            return cand, [(d, f)], cd, bad
        bad.add(_key(d, f))
    return text, [], diags, bad
