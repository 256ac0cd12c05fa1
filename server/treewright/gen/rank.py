"""Ranking candidate trees: by the validator, then by coverage of the description, then (when a task
is given) by the simulator.

``coverage(description, palette, text)`` measures what a reader of the description would check first:
- **actions**: every action the description names (the quoted names of "The available actions are:",
  or palette nodes quoted or named in the text) appears in the tree;
- **values**: every number and quoted string of the description (number words as digits) is an
  attribute value of the tree. Numbers that are thresholds or readings may legitimately not appear;
  every candidate misses them alike, so the ranking is not changed by them;
- **cues**: the structure follows the words: "up to N attempts/times/tries" or "at most N attempts" →
  a RetryUntilSuccessful with num_attempts N; "repeat N times", "N rounds / laps / cycles", "do this N times"
  → a Repeat with num_cycles N; "until" →
  a loop (RetryUntilSuccessful, Repeat or KeepRunningUntilFailure) with one of the palette's conditions
  under it (the check that ends it); "otherwise", "else", "if ... fails", "in case of failure / an error",
  "on failure / error", "if anything goes wrong", "should ... fail" → an alternative (Fallback,
  ReactiveFallback, IfThenElse, WhileDoElse) with two children at least.
The score is the mean of the three fractions that apply.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from ..bt.document import element_children, node_type
from ..bt.parse import parse_xml
from . import grounding as G
from .prompts import actions_named_in

_LOOPS = ("RetryUntilSuccessful", "Repeat", "KeepRunningUntilFailure", "RetryUntilSuccesful")
_ALTERNATIVES = ("Fallback", "ReactiveFallback", "IfThenElse", "WhileDoElse")
_N = G.COUNT
_CUE_RETRY = re.compile(r"\b(?:up to|at most|maximum of|max(?:imum)?)\s+" + _N + r"\s+(?:attempts?|times|tries|retries)\b"
                        r"|\b" + _N + r"\s+(?:attempts|tries)\b"
                        r"|\bafter\s+" + _N + r"\s+(?:observations|attempts|tries|failures)\b", re.I)
_CUE_REPEAT = re.compile(r"\brepeat(?:s|ed)?\b[^.;]*?\b" + _N + r"\s+times\b|\b" + _N + r"\s+times\b[^.;]*\brepeat"
                         r"|\b" + _N + r"\s+(?:rounds|laps|cycles)\b"
                         r"|\b(?:do|does|run|runs|perform|performs)\s+(?:this|it|that|these steps)\s+" + _N + r"\s+times\b", re.I)
_CUE_UNTIL = re.compile(r"\buntil\b", re.I)
_CUE_ALT = re.compile(r"\botherwise\b|\belse\b|\bif\b[^.;]*\bfails?\b|\bin case of (?:an? |any )?(?:failure|error|problem)\b"
                      r"|\bon (?:any )?(?:failure|error)\b|\bif that fails\b|\bif (?:anything|something) goes wrong\b"
                      r"|\bshould\b[^.;]{0,40}\bfail\b|\b\w+ fails\s*(?:->|:)", re.I)


@dataclass
class Coverage:
    actions: list[str] = field(default_factory=list)  # named in the description
    actions_missing: list[str] = field(default_factory=list)
    values: list[str] = field(default_factory=list)
    values_missing: list[str] = field(default_factory=list)
    cues: list[str] = field(default_factory=list)
    cues_missing: list[str] = field(default_factory=list)

    @property
    def score(self) -> float:
        parts = [1 - len(m) / len(a) for a, m in ((self.actions, self.actions_missing), (self.values, self.values_missing),
                                                   (self.cues, self.cues_missing)) if a]
        return sum(parts) / len(parts) if parts else 1.0

    def summary(self) -> str:
        bits = []
        for label, a, m in (("actions", self.actions, self.actions_missing), ("values", self.values, self.values_missing),
                            ("structure cues", self.cues, self.cues_missing)):
            if a:
                bits.append(f"{len(a) - len(m)}/{len(a)} {label}")
        return ", ".join(bits) if bits else "nothing to cover"

    def to_dict(self) -> dict:
        return {"score": round(self.score, 3), "actions_missing": self.actions_missing,
                "values_missing": self.values_missing, "cues_missing": self.cues_missing, "summary": self.summary()}


def _tree_facts(text: str):
    """(node tags, attribute values, {(tag, attr): [values]}) of a tree, tolerant of broken XML."""
    tags, values, by = [], [], {}
    for m in re.finditer(r"<([A-Za-z_][\w.-]*)((?:\s+[\w.:-]+\s*=\s*(?:\"[^\"]*\"|'[^']*'))*)\s*/?>", text or ""):
        tag = m.group(1)
        tags.append(tag)
        for a in re.finditer(r"([\w.:-]+)\s*=\s*(?:\"([^\"]*)\"|'([^']*)')", m.group(2)):
            v = a.group(2) if a.group(2) is not None else a.group(3)
            values.append(v)
            by.setdefault((tag, a.group(1)), []).append(v)
    return tags, values, by


def _same_number(a: str, b: str) -> bool:
    try:
        return float(a) == float(b)
    except ValueError:
        return False


def named_nodes(description: str, palette) -> list[str]:
    """The palette's nodes (as the palette spells them) that the description names: the actions coverage
    counts, where the palette has them."""
    user = {m.name.lower(): m.name for m in palette.user.values()} if palette is not None else {}
    return [user[a.lower()] for a in coverage(description, palette, "").actions if a.lower() in user]


def coverage(description: str, palette, text: str) -> Coverage:
    desc = description or ""
    tags, values, by = _tree_facts(text)
    tagset = {t.lower() for t in tags}
    cov = Coverage()
    user = {m.name.lower(): m.name for m in palette.user.values()} if palette is not None else {}
    named = actions_named_in(desc)
    quoted = G.quoted_in(desc)
    acts = []
    for n in named + [q for q in quoted if q.lower() in user]:
        if n.lower() not in [a.lower() for a in acts]:
            acts.append(n)
    cov.actions = acts
    cov.actions_missing = [a for a in acts if a.lower() not in tagset]
    # values: numbers and quoted strings outside the action list
    m = re.search(r"available actions are:?", desc, re.I)
    body = desc[: m.start()] if m else desc
    action_names = {a.lower() for a in acts} | set(user)
    vals = []
    # a number inside a quoted value ("P-17", "office 204") is part of that value, not a value of its own
    for v in G.numbers_in(G.without_quoted(body)) + [q for q in G.quoted_in(body) if q.lower() not in action_names]:
        if v not in vals:
            vals.append(v)
    cov.values = vals
    low = {v.lower() for v in values}

    def used(v):
        if v.lower() in low:
            return True
        return any(_same_number(v, x) for x in values)
    cov.values_missing = [v for v in vals if not used(v)]
    # structure cues
    for rx, tag, attr in ((_CUE_RETRY, "RetryUntilSuccessful", "num_attempts"), (_CUE_REPEAT, "Repeat", "num_cycles")):
        for mm in rx.finditer(body):
            n = G.count_value(next(g for g in mm.groups() if g))
            cue = f"{tag} {attr}={n}"
            if cue not in cov.cues:
                cov.cues.append(cue)
                if n not in by.get((tag, attr), []):
                    cov.cues_missing.append(cue)
    root = _element_tree(text)
    conditions = {m.name for m in palette.user.values() if m.category == "Condition"} if palette is not None else set()
    if _CUE_UNTIL.search(body):
        cov.cues.append("a loop for 'until'")
        if not _has_until_loop(root, tags, conditions):
            cov.cues_missing.append("a loop for 'until'")
    if _CUE_ALT.search(body):
        cov.cues.append("an alternative for 'otherwise/on failure'")
        if not _has_alternative(root, tags):
            cov.cues_missing.append("an alternative for 'otherwise/on failure'")
    return cov


def _element_tree(text: str):
    """The tree's root element when the text parses (safely: bt.parse), else None."""
    if not text:
        return None
    return parse_xml(text).root


def _has_alternative(root, tags: list[str]) -> bool:
    """An alternative the words can mean: a Fallback, IfThenElse, ... with two children at least (a Fallback
    with one child has nothing to fall back on). Text that does not parse: the tag alone."""
    if root is None:
        return any(t in _ALTERNATIVES for t in tags)
    return any(len(element_children(el)) >= 2 for el in root.iter(*_ALTERNATIVES))


def _has_until_loop(root, tags: list[str], conditions: set[str]) -> bool:
    """A loop that can end when the condition holds: one with a condition under it (where the palette has
    conditions; a loop that never checks one only ends by chance). Text that does not parse: the tag alone."""
    if root is None:
        return any(t in _LOOPS for t in tags)
    for el in root.iter(*_LOOPS):
        if not conditions or any(isinstance(d.tag, str) and node_type(d) in conditions for d in el.iter()):
            return True
    return False
