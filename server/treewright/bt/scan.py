"""The tolerant tag scanner: start tags of any text, well-formed or not, in linear time.

The editor features read every text a person types, and most of those are broken XML: a start
tag without its '>', an open quote. This scanner uses possessive quantifiers (Python 3.11+), so
no input makes it backtrack: a start tag that is not closed by '>' ends where its attributes do
and counts as childless. It yields the same TagPos records (bt.tags) as the positions of a parsed
document (treewright.bt.parse), which, for well-formed text, agree with it (test/core/test_parse.py).
ScannedElement reads a scanned tag as lxml's elements are read, so that readers of lxml elements (a
document's own <TreeNodesModel>: bt.palette) read a text being typed too.
"""
from __future__ import annotations

import re

from .tags import TagPos
from .text import Span

_TOKEN = re.compile(
    r"<!--.*?(?:-->|\Z)"
    r"|<!\[CDATA\[.*?(?:\]\]>|\Z)"
    r"|<\?.*?(?:\?>|\Z)"
    r"|<!(?P<decl>[A-Za-z]*+)"
    r"|</(?P<end>[^\s<>]*+)\s*+>?+"
    r"|<(?P<name>[^\s/>!?<\"'=]++)"
    r"(?P<attrs>(?:[^<>\"'/]++|\"[^\"<]*+\"?+|'[^'<]*+'?+|/(?!>))*+)"
    r"(?P<close>/?+)(?P<gt>>?+)",
    re.S,
)


def scan_tags(text: str) -> list[TagPos]:
    """Start tags in document order, with parents and matching end tags."""
    tags: list[TagPos] = []
    stack: list[int] = []
    for m in _TOKEN.finditer(text):
        name = m.group("name")
        if name is not None:
            closed = bool(m.group("gt"))
            t = TagPos(
                name=name,
                start=m.start(),
                start_tag_end=m.end(),
                name_span=Span(m.start("name"), m.end("name")),
                self_closing=bool(m.group("close")) or not closed,
                attrs_text_start=m.start("attrs"),
                attrs_text=m.group("attrs"),
                parent=stack[-1] if stack else None,
            )
            tags.append(t)
            if not t.self_closing:
                stack.append(len(tags) - 1)
            continue
        end = m.group("end")
        if end is not None:
            for k in range(len(stack) - 1, -1, -1):  # the nearest open tag of that name
                if tags[stack[k]].name == end:
                    tags[stack[k]].end_tag = Span(m.start(), m.end())
                    del stack[k:]
                    break
    return tags


_REF = re.compile(r"&(?:(amp|lt|gt|quot|apos)|#([0-9]{1,7})|#x([0-9A-Fa-f]{1,6}));")
_NAMED = {"amp": "&", "lt": "<", "gt": ">", "quot": '"', "apos": "'"}


def _ref(m: re.Match) -> str:
    if m.group(1):
        return _NAMED[m.group(1)]
    code = int(m.group(2)) if m.group(2) else int(m.group(3), 16)
    if code == 0 or code > 0x10FFFF or 0xD800 <= code <= 0xDFFF:
        return m.group()  # not a character: kept as written, as an unknown entity is
    return chr(code)


def unescape(raw: str) -> str:
    """XML's character and entity references replaced (the five entities, &#N;, &#xN;); anything else that
    starts with '&' stays as written, as tinyxml2 keeps it."""
    return _REF.sub(_ref, raw) if "&" in raw else raw


def _lines(s: str) -> str:
    return s.replace("\r\n", "\n").replace("\r", "\n") if "\r" in s else s


def children_of(tags: list[TagPos]) -> dict[int | None, list[int]]:
    """Tag index (None: the top) -> the indices of its child tags, in document order."""
    out: dict[int | None, list[int]] = {}
    for i, t in enumerate(tags):
        out.setdefault(t.parent, []).append(i)
    return out


class ScannedElement:
    """One scanned tag read as lxml's elements are read: ``tag``, ``get(name)`` (the value as an XML parser
    gives it: references replaced, literal blanks normalised to spaces), ``text`` (the characters before the
    first child, CDATA included) and iteration over its child tags. So a reader of lxml elements
    (``bt.palette.models_from_tree_nodes_model``) reads a text being typed with the same rules."""

    __slots__ = ("_text", "_tags", "_children", "_i")

    def __init__(self, text: str, tags: list[TagPos], index: int, children: dict[int | None, list[int]] | None = None):
        self._text = text
        self._tags = tags
        self._children = children if children is not None else children_of(tags)
        self._i = index

    @property
    def tag(self) -> str:
        return self._tags[self._i].name

    def get(self, name: str, default=None):
        a = self._tags[self._i].attr(name)
        if a is None:
            return default
        v = a.value
        if "\r" in v or "\n" in v or "\t" in v:
            v = v.replace("\r\n", " ").replace("\r", " ").replace("\n", " ").replace("\t", " ")
        return unescape(v)

    @property
    def text(self) -> str | None:
        t = self._tags[self._i]
        if t.self_closing:
            return None
        text, pos, parts = self._text, t.start_tag_end, []
        while True:  # line ends normalised first (as the parser reads the file), then references replaced
            lt = text.find("<", pos)
            parts.append(unescape(_lines(text[pos:] if lt < 0 else text[pos:lt])))
            if lt < 0 or not text.startswith("<![CDATA[", lt):
                break
            end = text.find("]]>", lt + 9)
            parts.append(_lines(text[lt + 9:] if end < 0 else text[lt + 9:end]))
            if end < 0:
                break
            pos = end + 3
        return "".join(parts) or None

    def __iter__(self):
        for c in self._children.get(self._i, ()):
            yield ScannedElement(self._text, self._tags, c, self._children)
