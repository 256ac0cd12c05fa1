"""The tolerant tag scanner: start tags of any text, well-formed or not, in linear time.

The editor features read every text a person types, and most of those are broken XML: a start
tag without its '>', an open quote. This scanner uses possessive quantifiers (Python 3.11+), so
no input makes it backtrack: a start tag that is not closed by '>' ends where its attributes do
and counts as childless. It yields the same TagPos records as the positions of a parsed document
(treewright.bt.parse), which, for well-formed text, agree with it (test/core/test_parse.py).
"""
from __future__ import annotations

import re

from .parse import TagPos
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
