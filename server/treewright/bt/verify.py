"""Is the text some edits leave still well-formed XML? The checker asks it for every fix before the fix
is offered (treewright.check.drop_unparsable).

A fix is a few edits in a well-formed document. Reparsing the whole result per fix would cost a
parse per finding (a file with 20,000 findings), so the check is local and exact:

- edits inside one start tag (attribute renames, values, insertions): that start tag, edited, is
  parsed on its own (as an empty element), which finds duplicate attributes, stray quotes, bad names;
- other edits (removing or unwrapping an element, renaming a tag): the smallest run of whole
  siblings (elements, comments, text) that covers the edits is parsed, edited, inside as many
  wrapper elements as the parent is deep, so the depth limit holds too. Replacing a run of
  content by well-formed content leaves the document well-formed;
- anything else (edits around the root, namespace prefixes declared further out, markup
  declarations in the new text) falls back to parsing the whole result, within a budget.

Small documents are simply reparsed whole (faster than the bookkeeping).
"""
from __future__ import annotations

import bisect
import re
import threading

from lxml import etree

from .parse import MAX_BYTES, ParsedXml, TagPos, parse_xml
from .scan import scan_tags
from .text import TextEdit, apply_edits

#: documents up to this many characters are reparsed whole for each fix
FULL_PARSE_BELOW = 16384
_MISC = re.compile(r"<!--.*?-->|<!\[CDATA\[.*?\]\]>|<\?.*?\?>", re.S)
_RISKY = ("\x00", "<!DOCTYPE", "<!ENTITY", "<?xml")


_LOCAL = threading.local()


def _parser():
    """One parser per thread (making one costs more than parsing a start tag)."""
    p = getattr(_LOCAL, "parser", None)
    if p is None:
        p = _LOCAL.parser = etree.XMLParser(resolve_entities=False, load_dtd=False, no_network=True,
                                            huge_tree=False, remove_comments=False, collect_ids=False)
    return p


def _wellformed(fragment: str) -> bool:
    try:
        etree.fromstring(fragment.encode("utf-8", "surrogatepass"), _parser())
        return True
    except (etree.XMLSyntaxError, ValueError, UnicodeEncodeError):
        return False


def result_parses(text: str, tolerated: int | None = None) -> bool:
    """Does treewright's parser accept the text (what a fix's result must satisfy)? With ``tolerated``,
    also: no more spots that only tinyxml2 accepts (BT007: a bare '&', an unknown entity) than that,
    so a fix never turns XML into something only BehaviorTree.CPP reads."""
    p = parse_xml(text)
    return p.root is not None and (tolerated is None or len(p.tolerated) <= tolerated)


class FixVerifier:
    """Answers ``ok(edits)`` for many fixes of one well-formed document."""

    def __init__(self, parsed: ParsedXml, full_parse_below: int | None = None):
        self.parsed = parsed
        self.text = parsed.text
        n = len(self.text)
        self.small = n < (FULL_PARSE_BELOW if full_parse_below is None else full_parse_below)
        self.budget = max(4 * n, 1 << 20)  # characters of whole-document reparses left
        self.ns = "xmlns" in self.text
        self._tags: list[TagPos] | None = None
        self._starts: list[int] = []
        self._children: dict[int | None, list[int]] = {}
        self._child_starts: dict[int | None, list[int]] = {}
        self._depth: list[int] = []
        self._misc: list[tuple[int, int]] | None = None
        self._misc_starts: list[int] = []

    # -- entry point ------------------------------------------------------------------------
    def ok(self, edits: list[TextEdit]) -> bool:
        if self.parsed.root is None:
            return False
        if not edits:
            return True
        try:
            lo = min(e.start for e in edits)
            hi = max(e.end for e in edits)
            if lo < 0 or hi > len(self.text) or any(e.end < e.start for e in edits):
                return False
            grow = sum(len(e.new_text) - (e.end - e.start) for e in edits)
            if len(self.text) + grow > MAX_BYTES:
                return self._full(edits)
            if self.small or any(r in e.new_text for e in edits for r in _RISKY):
                return self._full(edits)
            verdict = self._local(edits, lo, hi)
        except ValueError:  # overlapping edits
            return False
        if verdict is None or (verdict is False and (self.ns or self.parsed.tolerated)):
            return self._full(edits)  # (strict XML refused a fragment that may hold a spot tinyxml2 takes)
        return verdict

    def _full(self, edits) -> bool:
        try:
            new = apply_edits(self.text, edits)
        except ValueError:
            return False
        if not self.small:
            if self.budget < len(new):
                return False  # out of budget: offer nothing unproven
            self.budget -= len(new)
        return result_parses(new, len(self.parsed.tolerated))

    # -- local checks -----------------------------------------------------------------------
    def _table(self) -> list[TagPos]:
        if self._tags is None:
            self._tags = tags = scan_tags(self.text)
            self._starts = [t.start for t in tags]
            depth = []
            for i, t in enumerate(tags):
                self._children.setdefault(t.parent, []).append(i)
                depth.append(0 if t.parent is None else depth[t.parent] + 1)
            self._depth = depth
            self._child_starts = {p: [tags[i].start for i in kids] for p, kids in self._children.items()}
        return self._tags

    def _misc_spans(self) -> list[tuple[int, int]]:
        if self._misc is None:
            self._misc = [(m.start(), m.end()) for m in _MISC.finditer(self.text)] if (
                "<!" in self.text or "<?" in self.text) else []
            self._misc_starts = [s for s, _e in self._misc]
        return self._misc

    def _local(self, edits, lo: int, hi: int) -> bool | None:
        """True/False when decided locally, None: parse the whole result."""
        tags = self._table()
        k = bisect.bisect_right(self._starts, lo) - 1
        i = k if k >= 0 else None
        while i is not None:
            t = tags[i]
            close = t.start_tag_end - (2 if t.self_closing else 1)  # where '/>' or '>' begins
            if t.start < lo and hi <= close:
                return self._start_tag(t, edits)
            if t.end_tag is not None and t.start_tag_end <= lo and hi <= t.end_tag.start:
                return self._content(i, edits, lo, hi)
            if t.end_tag is None and not t.self_closing:
                return None  # the scanner found no end tag: not the well-formed case
            i = t.parent
        return None

    def _start_tag(self, t: TagPos, edits) -> bool:
        s, e = t.start, t.start_tag_end
        new = apply_edits(self.text[s:e], [TextEdit(x.start - s, x.end - s, x.new_text) for x in edits])
        if not t.self_closing:
            # the end tag stays as it is: the name must too
            n = len(t.name) + 1
            if new[:n] != "<" + t.name or new[n:n + 1] not in (" ", "\t", "\r", "\n", ">", "/"):
                return False
            new = new[:-1] + "/>"
        return _wellformed(new)

    def _content(self, p: int, edits, lo: int, hi: int) -> bool:
        tags = self._tags
        w0, w1 = lo, hi
        kids = self._children.get(p, [])
        ks = self._child_starts.get(p, [])
        j = max(bisect.bisect_right(ks, lo) - 1, 0)
        while j < len(kids):
            c = tags[kids[j]]
            if c.start >= max(hi, lo + 1):
                break
            if c.start < max(hi, lo + 1) and lo < c.end:
                w0, w1 = min(w0, c.start), max(w1, c.end)
            j += 1
        misc = self._misc_spans()
        if misc:
            m = max(bisect.bisect_right(self._misc_starts, w0) - 1, 0)
            while m < len(misc) and misc[m][0] < max(w1, w0 + 1):
                ms, me = misc[m]
                if ms < max(w1, w0 + 1) and w0 < me:
                    w0, w1 = min(w0, ms), max(w1, me)
                m += 1
        text = self.text
        parent = tags[p]
        # never split a character or entity reference
        amp = text.rfind("&", parent.start_tag_end, w0)
        if amp >= 0 and "<" not in text[amp:w0] and text.find(";", amp, w0) < 0:
            w0 = amp
        amp = text.rfind("&", w0, w1)
        if amp >= 0 and text.find(";", amp, w1) < 0:
            semi = text.find(";", w1)
            w1 = semi + 1 if semi >= 0 else w1
        window = apply_edits(text[w0:w1], [TextEdit(x.start - w0, x.end - w0, x.new_text) for x in edits])
        levels = self._depth[p] + 1
        return _wellformed("<w>" * levels + window + "</w>" * levels)
