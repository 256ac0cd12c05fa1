"""Where a start tag, its attributes and its end tag sit in a text: the records that the parser (bt.parse,
positions of a well-formed document, found on demand) and the tolerant scanner (bt.scan, any text) both
yield, so that either can fall back on the other."""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from .text import Span

_ATTR = re.compile(r"([^\s=/>\"']++)(?:\s*+=\s*+(?:\"([^\"]*+)\"?|'([^']*+)'?))?")


@dataclass
class AttrPos:
    name: str
    value: str
    name_span: Span
    value_span: Span  # inside the quotes
    span: Span  # name="value", quotes included


@dataclass
class TagPos:
    """Where one element sits in the text."""

    name: str
    start: int  # offset of '<'
    start_tag_end: int  # offset after '>' of the start tag
    name_span: Span
    self_closing: bool
    attrs_text_start: int
    attrs_text: str
    end_tag: Span | None = None  # the end tag, when not self-closing
    parent: int | None = None  # index of the parent tag
    _attrs: list[AttrPos] | None = field(default=None, repr=False)
    _by_name: dict[str, object] | None = field(default=None, repr=False)  # name -> re.Match, then AttrPos

    @property
    def end(self) -> int:
        return self.end_tag.end if self.end_tag else self.start_tag_end

    @property
    def span(self) -> Span:
        return Span(self.start, self.end)

    @property
    def start_tag(self) -> Span:
        return Span(self.start, self.start_tag_end)

    @property
    def attrs(self) -> list[AttrPos]:
        if self._attrs is None:
            self._attrs = [self._attr_pos(m) for m in _ATTR.finditer(self.attrs_text)]
        return self._attrs

    def attr(self, name: str) -> AttrPos | None:
        """The first attribute of that name. Matches are indexed by name once (an element may have
        thousands of attributes); only the one asked for is made into an AttrPos."""
        if self._by_name is None:
            by: dict[str, object] = {}
            for m in _ATTR.finditer(self.attrs_text):
                by.setdefault(m.group(1), m)
            self._by_name = by
        m = self._by_name.get(name)
        if m is None or isinstance(m, AttrPos):
            return m
        a = self._by_name[name] = self._attr_pos(m)
        return a

    def _attr_pos(self, m: re.Match) -> AttrPos:
        base = self.attrs_text_start
        g = 2 if m.group(2) is not None else 3
        if m.group(g) is None:
            vs = ve = base + m.end()
            value = ""
        else:
            vs, ve = base + m.start(g), base + m.end(g)
            value = m.group(g)
        return AttrPos(m.group(1), value, Span(base + m.start(1), base + m.end(1)), Span(vs, ve),
                       Span(base + m.start(), base + m.end()))
