"""Grounded decoding: the literal values a task description and its palette give.

A small model under the plain grammar may write any value for a port, so it
invents them ("Station E" in a world with stations A-D, coordinates from
nowhere). ``ground(description, palette)`` collects the values the text
actually offers, and ``build_grammar(palette, opts, grounding)`` restricts a
port's literal value to them (a blackboard key ``{key}`` is always allowed).

What is collected:

* numbers: every number of the description as written (``3``, ``-3``, ``2.5``;
  coordinates ``(2, 3)`` give ``2`` and ``3``), the number words one..twenty and
  once/twice/thrice as digits, and the numbers (in digits: a doc's "one of" is no
  value) in palette port defaults, port docs and node descriptions;
* strings: every quoted string of the description ("Button R", 'Station A'),
  the quoted strings of palette port docs and node descriptions (``one of
  "Parking", "Station A"``), the defaults of palette string ports, and every run
  of 1 to 4 words of the description (words are ``[A-Za-z0-9_-]+``; a run does
  not cross punctuation), as written and in lowercase, so that an unquoted name
  (``go to the kitchen``) grounds ``kitchen``. At most ``max_spans`` runs are
  kept (shortest runs first), so the grammar stays small and fast to compile.

Where the restriction does NOT apply (the port keeps the free rule), and why:

* free-text ports (a name such as ``message``/``text``/``speech`` or a doc such
  as "the text to say", see ``FREE_TEXT_WORDS``/``FREE_TEXT_DOC``): their value
  is prose the model composes, not a name from the world;
* ports whose type is neither string, number nor bool (``Pose``, ``BT::Any``,
  custom types): their literal syntax is the node's own (``1;2;3``), which a
  word list cannot describe;
* bool, NodeStatus and other enumerations: already a closed set;
* output ports: always blackboard keys;
* built-in ports other than RetryUntilSuccessful.num_attempts,
  Repeat.num_cycles and the millisecond ports (Timeout.msec, Delay.delay_msec,
  Sleep.msec): their values are tree plumbing (Parallel counts, ...), not
  something a description names;
* a port for which nothing grounded fits its type (no number in the text for a
  ``double`` port, no value short enough for ``max_value_chars``): the free rule
  rather than an empty, undecodable choice.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from decimal import Decimal, InvalidOperation

from ..bt.palette import Palette, PortModel
from ..check import types as T

#: tokens of a port name that mark a free-text port (matched against the name split at ``_``, ``-``
#: and camelCase, lowercase, so label_text, speechText, log_msg all match): values a model composes
#: as prose (something to say, show or log), so grounding them to words of the description would
#: only mangle the sentence.
FREE_TEXT_WORDS = frozenset([
    "message", "msg", "text", "phrase", "speech", "sentence", "comment", "description", "desc", "prompt",
    "query", "question", "answer", "log", "note", "notes", "utterance", "say", "speak", "tts", "caption",
    "instruction", "instructions", "reason", "explanation", "announcement", "greeting", "body", "content",
])
#: a port doc that says the value is free text
FREE_TEXT_DOC = re.compile(
    r"\b(free[- ]?(form|text)|any (text|string|sentence|message)|(text|sentence|message|phrase) to "
    r"(say|speak|show|display|log|print|send)|to (say|speak|announce|display|print|log)|spoken|"
    r"human[- ]readable|natural[- ]language)\b", re.I)

NUMBER_WORDS = {
    "zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
    "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15,
    "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19, "twenty": 20,
    "once": 1, "twice": 2, "thrice": 3,
}
#: a number; digits after a code's letters and hyphen ("MH-22", "LC-07") belong to the code ("x-1" stays a number)
_NUMBER = re.compile(r"(?<![A-Za-z0-9_.])(?<![A-Za-z]{2}-)-?\d+(?:\.\d+)?")
#: a count as a regex group: digits or a number word ("up to (3|three) attempts"), longest words first
COUNT = r"(\d+|" + "|".join(sorted(NUMBER_WORDS, key=len, reverse=True)) + r")"


def count_value(s: str) -> str:
    """A count as digits: "five" -> "5", "3" -> "3"."""
    w = s.lower()
    return str(NUMBER_WORDS[w]) if w in NUMBER_WORDS else w
_NUMBER_WORD = re.compile(r"\b(" + "|".join(NUMBER_WORDS) + r")\b", re.I)
#: "one" as a pronoun, not a count: "the next one", "another one", "each one", "one of the", "one by one",
#: "no one", "the one that", "one at a time"
_PRONOUN_ONE = (re.compile(r"\b(?:the|by|next|another|each|every|this|that|which|any|no|last|first|other|new|right|"
                           r"same|red|blue|green|big|small|closest|nearest)\s+(one)\b", re.I),
                re.compile(r"\b(one)\s+(?:of|by|another|after|that|which|who|at a time)\b", re.I))
#: "once" as a conjunction, not a count: "Once inside, ...", "once the door is open"
_CONJUNCTION_ONCE = (re.compile(r"(?:^|[.;:!?]\s+)(once)\b", re.I),
                     re.compile(r"\b(once)\s+(?:the|it|its|inside|done|finished|there|all|a|an|you|we|they|complete|"
                                r"completed|arrived|ready|in|at|on|this|that|every|each|he|she|both)\b", re.I),
                     re.compile(r"\b(once)\s*,", re.I))
#: the number of a step in a written procedure: "1) ...", "(2) ...", "3. ..." at the start or after ";" / a blank
STEP_MARKER = re.compile(r"(?:^|(?<=\n)|(?<=[;:.!?]\s))(?:\(\d{1,2}\)|\d{1,2}\)|\d{1,2}\.(?=\s))(?=\s)")


#: a reference to steps by their numbers: "repeat (1)-(2)", "redo steps 2 to 4", "do step 3"
STEP_REF = re.compile(r"\b(?:repeat|redo|do|perform|run)\s+(?:the\s+)?(?:steps?\s+(\d{1,2})(?:\s*(?:-|\u2013|to|through|and)\s*"
                      r"(\d{1,2}))?|\((\d{1,2})\)(?:\s*(?:-|\u2013|to|through|and)\s*\((\d{1,2})\))?)(?=\s|$|[,;.])", re.I)


def without_step_markers(text: str) -> str:
    """The text with the numbers of a procedure's steps blanked ("1) rinse; 2) dry" → "  rinse;   dry"); the
    length is kept, so positions stay."""
    blank = STEP_MARKER.sub(lambda m: " " * len(m.group()), text or "")
    return STEP_REF.sub(lambda m: " " * len(m.group()), blank)


_QUOTED = re.compile(
    r'"([^"\n]{1,200})"'
    r"|(?<![A-Za-z0-9])'([^'\n]{1,200})'(?![A-Za-z0-9])"
    r"|\u201c([^\u201d\n]{1,200})\u201d"
    r"|\u2018([^\u2019\n]{1,200})\u2019")
#: a word; a decimal point between digits stays inside it ("0.04" is one word, not "0" and "04")
_WORD = re.compile(r"[A-Za-z0-9_-]+(?:\.[0-9]+)*")
#: words separated only by blanks (a run of 1-4 of them is a span; other punctuation ends a run)
_RUN = re.compile(r"[A-Za-z0-9_-]+(?:\.[0-9]+)*(?:[ \t]+[A-Za-z0-9_-]+(?:\.[0-9]+)*)*")
MAX_SPAN_WORDS = 4
MAX_SPANS = 1500


@dataclass
class Grounding:
    numbers: list[str] = field(default_factory=list)
    strings: list[str] = field(default_factory=list)


def _add(out: list[str], seen: set[str], v: str) -> None:
    v = v.strip()
    if v and v not in seen and not any(ord(c) < 0x20 for c in v):
        seen.add(v)
        out.append(v)


def numbers_in(text: str, words: bool = True) -> list[str]:
    """Numbers as written and (with ``words``) number words as digits, in order of appearance; "one" as a
    pronoun ("the next one", "one of the bins") is no number."""
    text = without_step_markers(text)
    found = [(m.start(), m.group()) for m in _NUMBER.finditer(text or "")]
    if words:
        pronoun = {m.start(1) for rx in _PRONOUN_ONE + _CONJUNCTION_ONCE for m in rx.finditer(text or "")}
        found += [(m.start(), str(NUMBER_WORDS[m.group().lower()])) for m in _NUMBER_WORD.finditer(text or "")
                  if m.start() not in pronoun]
    return [v for _, v in sorted(found)]


def quoted_in(text: str) -> list[str]:
    return [next(g for g in m.groups() if g is not None) for m in _QUOTED.finditer(text or "")]


def without_quoted(text: str) -> str:
    """The text with its quoted strings blanked out (a number inside "P-17" belongs to that string)."""
    return _QUOTED.sub(" ", text or "")


def spans_in(text: str, max_words: int = MAX_SPAN_WORDS) -> list[str]:
    """Every run of 1..max_words words that does not cross punctuation, shortest runs first."""
    by_len: list[list[str]] = [[] for _ in range(max_words)]
    for run in _RUN.finditer(text or ""):
        words = _WORD.findall(run.group())
        for i in range(len(words)):
            for n in range(1, max_words + 1):
                if i + n <= len(words):
                    by_len[n - 1].append(" ".join(words[i:i + n]))
    return [s for group in by_len for s in group]


def _palette_texts(palette: Palette):
    """(port or None, text) for every user model's port docs and node description."""
    for m in palette.user.values():
        yield None, m.description
        for p in m.ports.values():
            yield p, p.description


def ground(description: str, palette: Palette | None = None, max_spans: int = MAX_SPANS) -> Grounding:
    """The literal values ``description`` and the palette's (non-built-in) models give."""
    nums: list[str] = []
    seen_n: set[str] = set()
    strs: list[str] = []
    seen_s: set[str] = set()
    for v in numbers_in(description):
        _add(nums, seen_n, v)
    for v in quoted_in(description):
        _add(strs, seen_s, v)
    if palette is not None:
        for p, text in _palette_texts(palette):
            for v in numbers_in(text, words=False):  # a doc's "one of ..." is no value
                _add(nums, seen_n, v)
            for v in quoted_in(text):
                _add(strs, seen_s, v)
            if p is not None and p.default is not None:
                if T.kind(p.type) in ("int", "uint", "double"):
                    for v in numbers_in(p.default):
                        _add(nums, seen_n, v)
                elif is_stringish(p):
                    _add(strs, seen_s, p.default)
    spans = 0
    for s in spans_in(description):
        if spans >= max_spans:
            break
        for v in (s, s.lower()):
            if v not in seen_s:
                _add(strs, seen_s, v)
                spans += 1
    return Grounding(nums, strs)


# --- what a port may take ---------------------------------------------------------------------

def _name_tokens(name: str) -> list[str]:
    parts = re.sub(r"([a-z0-9])([A-Z])", r"\1 \2", name).replace("_", " ").replace("-", " ")
    return [t.lower() for t in parts.split()]


def is_free_text(port: PortModel) -> bool:
    toks = _name_tokens(port.name)
    return any(t in FREE_TEXT_WORDS for t in toks) or bool(FREE_TEXT_DOC.search(port.description or ""))


def is_stringish(port: PortModel) -> bool:
    """An untyped port or a string port (std::string ...)."""
    return not (port.type or "").strip() or T.kind(port.type) == "string"


def _dec(v: str) -> Decimal | None:
    try:
        d = Decimal(v)
    except InvalidOperation:
        return None
    return d if d.is_finite() else None


def numbers_for(kind: str, numbers: list[str]) -> list[str]:
    """The grounded numbers that are valid literals of an int/uint/double port."""
    return [n for n in numbers if T.literal_ok(kind, n)]


def as_milliseconds(numbers: list[str]) -> list[str]:
    """Every grounded number n as n*1000 (seconds to ms, when a whole number >= 0), then the numbers
    themselves that are already whole milliseconds."""
    out: list[str] = []
    seen: set[str] = set()
    for n in numbers:
        d = _dec(n)
        if d is not None and d >= 0:
            ms = d * 1000
            if ms == ms.to_integral_value():
                _add(out, seen, str(int(ms)))
    for n in numbers_for("uint", numbers):
        _add(out, seen, n)
    return out


#: built-in (node, port) -> how its value is grounded
BUILTIN_COUNT_PORTS = frozenset([("RetryUntilSuccessful", "num_attempts"), ("Repeat", "num_cycles")])
BUILTIN_MSEC_PORTS = frozenset([("Timeout", "msec"), ("Delay", "delay_msec"), ("Sleep", "msec")])
