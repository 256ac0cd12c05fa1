"""Builders of minimal text edits on a parsed document.

Each edit touches only the characters it must: removing an element or a
start/end tag that sits alone on its lines removes those lines whole; anything
else keeps the surrounding layout and comments.
"""
from __future__ import annotations

from .parse import ParsedXml, TagPos
from .text import TextEdit


def _line_bounds(text: str, start: int, end: int) -> tuple[int, int] | None:
    """If text[start:end] has only blanks around it on its lines, the whole-lines range."""
    ls = text.rfind("\n", 0, start) + 1
    if text[ls:start].strip(" \t"):
        return None
    le = text.find("\n", end)
    le = len(text) if le < 0 else le
    if text[end:le].strip(" \t\r"):
        return None
    return ls, min(le + 1, len(text))


def remove_span_lines(text: str, start: int, end: int) -> TextEdit:
    b = _line_bounds(text, start, end)
    if b:
        return TextEdit(b[0], b[1], "")
    # inline: also drop blanks just before it, keep one separator
    s = start
    while s > 0 and text[s - 1] in " \t":
        s -= 1
    if s > 0 and text[s - 1] not in "\n>":
        s = start
    return TextEdit(s, end, "")


def remove_element(parsed: ParsedXml, el) -> TextEdit:
    p = parsed.pos(el)
    return remove_span_lines(parsed.text, p.start, p.end)


def unwrap_element(parsed: ParsedXml, el) -> list[TextEdit]:
    """Replace an element by its content (start and end tags go, children stay as they are)."""
    p = parsed.pos(el)
    if p.self_closing or p.end_tag is None:
        return [remove_element(parsed, el)]
    return [
        remove_span_lines(parsed.text, p.start, p.start_tag_end),
        remove_span_lines(parsed.text, p.end_tag.start, p.end_tag.end),
    ]


def rename_tag(parsed: ParsedXml, el, new_name: str) -> list[TextEdit]:
    p = parsed.pos(el)
    edits = [TextEdit(p.name_span.start, p.name_span.end, new_name)]
    if p.end_tag is not None:
        s = p.end_tag.start + 2
        edits.append(TextEdit(s, s + len(p.name), new_name))
    return edits


def remove_attr(parsed: ParsedXml, el, name: str) -> TextEdit:
    a = parsed.attr_pos(el, name)
    s = a.span.start
    text = parsed.text
    while s > 0 and text[s - 1] in " \t\r\n":
        s -= 1
    return TextEdit(s, a.span.end, "")


def rename_attr(parsed: ParsedXml, el, name: str, new: str) -> TextEdit:
    a = parsed.attr_pos(el, name)
    return TextEdit(a.name_span.start, a.name_span.end, new)


def set_attr_value(parsed: ParsedXml, el, name: str, value: str) -> TextEdit:
    a = parsed.attr_pos(el, name)
    quote = parsed.text[a.value_span.start - 1] if a.value_span.start > a.name_span.end else '"'
    return TextEdit(a.value_span.start, a.value_span.end, escape_attr(value, quote if quote in "'\"" else '"'))


def insert_attr(parsed: ParsedXml, el, name: str, value: str) -> TextEdit:
    """Add name="value" after the last attribute (or the tag name)."""
    p: TagPos = parsed.pos(el)
    at = p.attrs[-1].span.end if p.attrs else p.name_span.end
    return TextEdit(at, at, f' {name}="{escape_attr(value)}"')


_ESCAPES = {"&": "&amp;", "<": "&lt;", "\n": "&#10;", "\r": "&#13;", "\t": "&#9;"}


def escape_attr(value: str, quote: str = '"') -> str:
    """The value as it must be written between `quote`s: &, < and that quote escaped, and the
    blanks an XML parser would turn into spaces (newline, return, tab) written as references."""
    table = {**_ESCAPES, quote: "&quot;" if quote == '"' else "&apos;"}
    if not any(c in value for c in table):
        return value
    return "".join(table.get(c, c) for c in value)


def move_before(parsed: ParsedXml, el, anchor) -> list[TextEdit]:
    """Move element ``el`` (with its children, comments inside it and its own layout) to just before its
    sibling ``anchor``. An element alone on its lines moves as whole lines re-indented to the anchor's
    indentation; an inline one moves as its text. The two edits never overlap (siblings' spans are disjoint)."""
    text = parsed.text
    p, a = parsed.pos(el), parsed.pos(anchor)
    if p is None or a is None or el.getparent() is not anchor.getparent() or el is anchor:
        raise ValueError("move_before needs two different siblings")
    lines = _line_bounds(text, p.start, p.end)
    a_lines = _line_bounds(text, a.start, a.end)
    if lines and a_lines:
        own_indent = text[lines[0]:p.start]
        new_indent = text[a_lines[0]:a.start]
        block = text[lines[0]:lines[1]]
        if not block.endswith("\n"):
            block += "\n"
        moved = "".join(new_indent + ln[len(own_indent):] if ln.startswith(own_indent) else ln
                        for ln in block.splitlines(keepends=True))
        return [TextEdit(lines[0], lines[1], ""), TextEdit(a_lines[0], a_lines[0], moved)]
    return [remove_span_lines(text, p.start, p.end), TextEdit(a.start, a.start, text[p.start:p.end])]
