"""Safe parsing of BehaviorTree.CPP XML, with exact ranges.

lxml (libxml2) decides well-formedness and builds the tree; it only knows the
line where a start tag *ends*, so positions are found in the text, on demand:
an element's document-order index (the checker knows it as it walks) names its
start tag, which is found by counting start tags (str.count per block of text,
then bisection), and a regex reads its name, attributes and end tag from there.
A file without findings pays nothing for positions. For text that is not
well-formed (the editor, while typing), treewright.bt.scan is the tolerant scanner.

Safety by construction: the parser never loads a DTD, never resolves an
entity, never touches the network; a DOCTYPE is rejected before lxml sees the
text; libxml2's depth limit (256, the same as BehaviorTree.CPP's) stays on; a
size limit is checked before anything else.
"""
from __future__ import annotations

import bisect
import re
from dataclasses import dataclass

from itertools import accumulate, compress, repeat
from operator import add, not_

from lxml import etree

from .scan import scan_tags
from .tags import AttrPos, TagPos
from .text import Span, TextIndex

#: the largest file checked: 20 MiB (20 x 2**20 = 20,971,520 bytes); BT005 beyond
MAX_BYTES = 20 * 1024 * 1024
MIB = 1024 * 1024
MAX_DEPTH = 256

_NOT_START = ("/", "!", "?")
_BLOCK = 1 << 15
#: a comment, CDATA section or PI with a '<' inside
_LT_IN_MISC = re.compile(r"<!--(?:[^<-]|-(?!->))*+<|<!\[CDATA\[(?:[^<\]]|\](?!\]>))*+<|<\?(?:[^<?]|\?(?!>))*+<")
_DECL = re.compile(r"<!DOCTYPE|<!ENTITY")


def _find2(text: str, pair: str) -> int:
    """text.find(pair) for '<!' or '<?': most trees hold no '!' or '?' at all, and a one-character
    search (memchr) is ten times faster than a search for a pair starting with the frequent '<'."""
    return text.find(pair) if pair[1] in text else -1
_MISC = re.compile(r"<!--.*?(?:-->|\Z)|<!\[CDATA\[.*?(?:\]\]>|\Z)|<\?.*?(?:\?>|\Z)", re.S)


_NEST = re.compile(
    r"<!--.*?-->|<!\[CDATA\[.*?\]\]>|<\?.*?\?>"
    r"|(?P<end></[^\s>]*\s*>)"
    r"|<[^\s/>!?<]++(?:[^<>\"'/]++|\"[^\"]*+\"|'[^']*+'|/(?!>))*+(?P<sc>/?)>",
    re.S,
)
_START_TAG = re.compile(r"<(?P<name>[^\s/>!?<]++)(?P<attrs>(?:[^<>\"'/]++|\"[^\"]*+\"|'[^']*+'|/(?!>))*+)(?P<close>/?)>")
_END_TAG = re.compile(r"</(?P<end>[^\s>]*)\s*>")


@dataclass
class SyntaxProblem:
    code: str
    message: str
    span: Span


class ParsedXml:
    """The lxml tree of a text plus lazy positions of its elements."""

    def __init__(self, text: str, root, problem: SyntaxProblem | None, bang: int | None = None, quest: int | None = None,
                 tolerated: "Tolerated | None" = None):
        self.text = text
        #: what tinyxml2 accepts and XML does not, repaired for lxml (warnings: BT007); the repaired text
        #: (same length) is the one start tags are counted in
        self.tolerated: list[SyntaxProblem] = tolerated.notes if tolerated else []
        self._base = tolerated.text if tolerated else text
        self.root = root  # lxml element or None
        self.problem = problem
        self.index = TextIndex(text)
        self._order: dict[int, int] | None = None
        self._pos_cache: dict[int, TagPos] = {}
        self._hint_el, self._hint_i = None, 0
        self._starts: list[int] | None = None  # every start tag's offset, once listed
        self._ctext: str | None = None
        self._blocks: list[int] = [0]  # for _jump
        self._marks = False  # comments or PIs are left in the counting text
        self._end_scanned = 0  # characters scanned for end tags so far
        self._table: list[TagPos] | None = None  # every tag with its end tag, once scans cost too much
        self._jumps = 0
        #: are there comments or processing instructions (nodes lxml counts in len(element))?
        #: where the first '<!' and '<?' are (-1: none); parse_xml has looked already
        self._bang = _find2(text, "<!") if bang is None else bang
        self._quest = _find2(text, "<?") if quest is None else quest
        self.has_misc_nodes = (self._bang >= 0 and text.find("<!--", self._bang) >= 0) or (
            self._quest >= 0 and text.find("<?", max(self._quest, 2)) >= 0)
        self._elements: list | None = None

    @property
    def elements(self) -> list:
        """All elements in document order (kept alive so identities hold)."""
        if self._elements is None:
            self._elements = [] if self.root is None else list(self.root.iter(etree.Element))
        return self._elements

    def hint(self, el, index: int) -> None:
        """Tell pos() the document-order index of el (the checker knows it while it walks)."""
        self._hint_el, self._hint_i = el, index

    def _index(self, el) -> int | None:
        if el is self._hint_el:
            return self._hint_i
        if self._order is None:
            els = self.elements
            self._order = dict(zip(map(id, els), range(len(els))))
        return self._order.get(id(el))

    def _start(self, i: int) -> int | None:
        """Offset of the i-th start tag (in lxml's document order): found by counting (_jump); after
        many jumps, every start tag is listed in one go (a few hundred jumps cost as much)."""
        if self._starts is None:
            if self._jumps < 256:
                self._jumps += 1
                return self._jump(i)
            self._starts = self._all_starts()
        return self._starts[i] if i < len(self._starts) else None

    def _counting_text(self) -> str:
        """The text in which start tags are counted: the text itself when no comment, CDATA section or
        PI holds a '<' (their own '<!' and '<?' are then counted out, see _count_starts), else a copy
        with those blanked (same length). Either way, a '<' followed by neither '/', '!' nor '?'
        opens a start tag."""
        if self._ctext is None:
            t = self._base
            self._ctext = t
            if self._bang >= 0 or self._quest >= 0:
                if _LT_IN_MISC.search(t, max(0, min(x for x in (self._bang, self._quest) if x >= 0))):
                    self._ctext = _MISC.sub(lambda m: " " * len(m.group()), t)
                else:  # no '<' inside them: leave the text, and count their own '<!' and '<?' out
                    self._marks = True
        return self._ctext

    def _count_starts(self, t: str, x1: int, x2: int) -> int:
        """Start tags beginning in [x1, x2) of the counting text."""
        c = t.count("<", x1, x2) - t.count("</", x1, x2 + 1)
        if self._marks:
            c -= t.count("<!", x1, x2 + 1) + t.count("<?", x1, x2 + 1)
        return c

    def _all_starts(self) -> list[int]:
        """Offsets of every start tag, by C-level passes (split, running sum, filter)."""
        pieces = self._counting_text().split("<")
        offsets = map(add, accumulate(map(len, pieces)), range(len(pieces) - 1))
        not_start = map(str.startswith, pieces[1:], repeat(_NOT_START))  # '</' (and '<!', '<?' if any were left)
        return list(compress(offsets, map(not_, not_start)))

    def _jump(self, i: int) -> int | None:
        """Offset of the i-th start tag without scanning the text before it: start tags are counted per
        block of text by str.count ('<' less '</', C-level) as far as needed, then the block holding the
        i-th is bisected the same way, and the last few hundred characters walked."""
        t = self._counting_text()
        n = len(t)
        blocks = self._blocks  # blocks[k]: start tags before offset k * _BLOCK
        while blocks[-1] <= i:
            x1 = (len(blocks) - 1) * _BLOCK
            if x1 >= n:
                return None
            x2 = min(x1 + _BLOCK, n)
            blocks.append(blocks[-1] + self._count_starts(t, x1, x2))
        k = bisect.bisect_right(blocks, i) - 1  # blocks[k] <= i < blocks[k + 1]
        lo, c = k * _BLOCK, blocks[k]
        hi = min(lo + _BLOCK, n)
        while hi - lo > 512:
            mid = (lo + hi) // 2
            cm = c + self._count_starts(t, lo, mid)
            if cm <= i:
                lo, c = mid, cm
            else:
                hi = mid
        find = t.find
        while True:
            j = find("<", lo)
            if j < 0:
                return None
            if not t.startswith(_NOT_START, j + 1):
                if c == i:
                    return j
                c += 1
            lo = j + 1

    def _end_tag(self, after: int, i: int) -> Span | None:
        """The end tag closing the i-th element, whose start tag ends at `after`: found by scanning its
        content. Those scans may cover twice the text in all; past that (findings on many nested
        elements with big contents), every start tag's end tag is listed in one scan instead."""
        if self._table is None:
            budget = 2 * len(self.text) - self._end_scanned
            depth = 1
            for m in _NEST.finditer(self._base, after):
                if m.start() - after > budget:
                    break
                if m.group("end") is not None:
                    depth -= 1
                    if depth == 0:
                        self._end_scanned += m.end() - after
                        return Span(m.start(), m.end())
                elif m.group("sc") == "":
                    depth += 1
            else:
                self._end_scanned += len(self.text) - after
                return None
            self._table = scan_tags(self._base)
        return self._table[i].end_tag if i < len(self._table) else None

    def pos(self, el) -> TagPos | None:
        """Where an element of the parsed tree sits: found on demand, cached."""
        if self.root is None:
            return None
        i = self._index(el)
        if i is None:
            return None
        cached = self._pos_cache.get(i)
        if cached is not None:
            return cached
        off = self._start(i)
        m = _START_TAG.match(self.text, off) if off is not None else None
        if m is None:
            return None
        self_closing = m.end("close") > m.start("close")
        t = TagPos(
            name=m.group("name"),
            start=m.start(),
            start_tag_end=m.end(),
            name_span=Span(m.start("name"), m.end("name")),
            self_closing=self_closing,
            attrs_text_start=m.start("attrs"),
            attrs_text=m.group("attrs"),
            end_tag=None if self_closing else self._end_tag(m.end(), i),
        )
        self._pos_cache[i] = t
        return t

    def element_span(self, el) -> Span:
        p = self.pos(el)
        return p.span if p else Span(0, 0)

    def name_span(self, el) -> Span:
        p = self.pos(el)
        return p.name_span if p else Span(0, 0)

    def attr_pos(self, el, name: str) -> AttrPos | None:
        p = self.pos(el)
        return p.attr(name) if p else None


def _offset_of(text: str, index: TextIndex, line: int, col: int) -> int:
    return index.offset(max(line - 1, 0), max(col - 1, 0))


def _utf8(text: str) -> bytes:
    """What lxml parses: lone surrogates (bytes a file's encoding did not allow, kept by bt.source) become
    U+FFFD, one character for one, so offsets stay; tinyxml2 too passes such bytes through."""
    try:
        return text.encode("utf-8")
    except UnicodeEncodeError:
        return re.sub("[\ud800-\udfff]", "\ufffd", text).encode("utf-8")


def parse_xml(text: str, max_bytes: int = MAX_BYTES) -> ParsedXml:
    """Parse text safely. Never raises on bad input: problems are reported."""
    data = None  # the UTF-8 bytes lxml parses, made once
    if len(text) > max_bytes or len(text) * 4 <= max_bytes:
        size = len(text)  # characters: a lower bound of the bytes, exact for ASCII; enough either way
    else:
        data = _utf8(text)
        size = len(data)
    if size > max_bytes:
        return ParsedXml(
            text,
            None,
            SyntaxProblem(
                "BT005",
                f"File is {size / MIB:.1f} MiB (at least {size:,} bytes); Treewright checks files up to "
                f"{max_bytes / MIB:g} MiB ({max_bytes:,} bytes). "
                "Split it into several files (BehaviorTree.CPP can include them) or raise the limit.",
                Span(0, 0),
            ),
        )
    if not text.strip():
        return ParsedXml(
            text,
            None,
            SyntaxProblem("BT001", 'The file is empty: start with <root BTCPP_format="4">.', Span(0, 0)),
        )
    if "\x00" in text:
        i = text.index("\x00")
        return ParsedXml(
            text,
            None,
            SyntaxProblem("BT001", "The file holds binary data (a NUL character): it is not an XML document.", Span(i, i + 1)),
        )
    bang, quest = _find2(text, "<!"), _find2(text, "<?")
    m = _DECL.search(text, bang) if bang >= 0 else None
    if m:
        return ParsedXml(
            text,
            None,
            SyntaxProblem(
                "BT002",
                "DOCTYPE and ENTITY declarations are not allowed in behavior tree files: "
                "Treewright (like BehaviorTree.CPP) never loads DTDs or expands entities. Remove the declaration.",
                Span(m.start(), m.end()),
            ),
        )
    parser = etree.XMLParser(
        resolve_entities=False,
        load_dtd=False,
        no_network=True,
        dtd_validation=False,
        huge_tree=False,
        remove_comments=False,
        collect_ids=False,
    )
    try:
        if data is None:
            data = _utf8(text)
        # an XML declaration naming another encoding would confuse lxml: we already decoded
        decl = re.match(rb"\s*<\?xml[^>]*\?>", data)
        if decl:  # blank it out in place (keeps offsets and lines)
            data = re.sub(rb"[^\n]", b" ", decl.group()) + data[decl.end():]
        root = etree.fromstring(data, parser)
    except etree.XMLSyntaxError as e:
        tol = tolerate(text)
        if tol.notes:  # what tinyxml2 accepts: parse the repaired text, report the spots as warnings
            again = parse_xml(tol.text, max_bytes)
            if again.root is not None:
                tol.restore(again.root)
                return ParsedXml(text, again.root, None, bang, quest, tol)
            if again.problem is not None:
                e_problem = again.problem
                return ParsedXml(text, None, e_problem)
        index = TextIndex(text)
        line, col = e.position if e.position else (1, 1)
        off = _offset_of(text, index, line, col)
        msg = e.msg or "XML syntax error"
        msg = re.sub(r", line \d+, column \d+$", "", msg)
        code = "BT001"
        if "Excessive depth" in msg or "depth" in msg.lower() and "exceed" in msg.lower():
            code = "BT004"
            msg = (
                f"The document nests deeper than {MAX_DEPTH} levels, the limit of libxml2 and of "
                "BehaviorTree.CPP. Flatten the tree, or move parts into SubTrees."
            )
        else:
            msg = f"XML is not well-formed: {msg}."
        end = off + 1 if off < len(text) else off
        return ParsedXml(text, None, SyntaxProblem(code, msg, Span(min(off, end), end)))
    except (ValueError, MemoryError) as e:  # e.g. invalid characters
        return ParsedXml(text, None, SyntaxProblem("BT001", f"XML could not be read: {e}.", Span(0, 0)))
    return ParsedXml(text, root, None, bang, quest)


# -- what tinyxml2 (BehaviorTree.CPP's XML parser) accepts and XML does not --------------------------------

_LT, _AMP = "\ufdd0", "\ufdd1"  # noncharacters standing in for '<' and '&' while lxml parses
_ENTITY_OK = re.compile(r"&(?:amp|lt|gt|quot|apos|#[0-9]{1,7}|#x[0-9A-Fa-f]{1,6});")
_TOL_TOKEN = re.compile(
    r"(?P<misc><!--.*?(?:-->|\Z)|<!\[CDATA\[.*?(?:\]\]>|\Z)|<\?.*?(?:\?>|\Z)|<![^>]*+>?)"
    r"|(?P<end></[^\s<>]*+\s*+>?)"
    r"|(?P<start><[^\s/>!?<\"'=]++(?:[^<>\"'/]++|\"[^\"]*+\"|'[^']*+'|/(?!>))*+(?P<sc>/?)>)"
    r"|(?P<lt><)"
    r"|(?P<text>[^<]++)",
    re.S,
)
_QUOTED = re.compile(r"\"[^\"]*+\"|'[^']*+'")
MAX_TOLERATED_NOTES = 50


@dataclass
class Tolerated:
    """The text with tinyxml2's leniencies repaired (same length, so every offset holds) and a note for
    each spot: '<' in an attribute value, a bare '&' or an unknown entity, text before the root element,
    elements after it."""

    text: str
    notes: list[SyntaxProblem]

    def restore(self, root) -> None:
        """Put the real characters back into the parsed tree's values and texts."""
        for el in root.iter():
            if isinstance(el.tag, str):
                for k, v in el.items():
                    if _LT in v or _AMP in v:
                        el.set(k, _real(v))
            if el.text and (_LT in el.text or _AMP in el.text):
                el.text = _real(el.text)
            if el.tail and (_LT in el.tail or _AMP in el.tail):
                el.tail = _real(el.tail)


def _real(v: str) -> str:
    return v.replace(_LT, "<").replace(_AMP, "&")


def _blank(t: str) -> str:
    return re.sub(r"[^\n]", " ", t)


def tolerate(text: str) -> Tolerated:
    """tinyxml2's leniencies, found and repaired for an XML parser. Nothing is expanded or loaded: a '&'
    that starts no XML entity stays a '&' (tinyxml2 keeps unknown entities as they are)."""
    out: list[str] = []
    notes: list[SyntaxProblem] = []

    def note(code_msg: str, start: int, end: int) -> None:
        if len(notes) < MAX_TOLERATED_NOTES:
            notes.append(SyntaxProblem("BT007", code_msg, Span(start, end)))

    def amps(seg: str, base: int, where: str) -> str:
        if "&" not in seg:
            return seg
        parts = []
        last = 0
        for i in [m.start() for m in re.finditer("&", seg)]:
            if _ENTITY_OK.match(seg, i):
                continue
            m = re.match(r"&[A-Za-z_][\w.-]*;|&#x?[0-9A-Za-z]*;", seg[i:])
            if m:
                ent = m.group()
                note(f"{ent} is not an XML entity (XML knows &amp; &lt; &gt; &quot; &apos; and &#N;); BehaviorTree.CPP's "
                     f"parser, tinyxml2, keeps the text {ent} as it is, but other XML tools refuse the file. "
                     f"Write &amp;{ent[1:]} for the same text.", base + i, base + i + len(ent))
            elif notes and notes[-1].span.end == base + i and text[base + i - 1] == "&" and notes[-1].message.startswith("A bare"):
                notes[-1].span = Span(notes[-1].span.start, base + i + 1)  # '&&': one note
            else:
                note(f"A bare '&' {where} is not allowed in XML; tinyxml2 (BehaviorTree.CPP's parser) keeps it, but "
                     "Groot2, editors and other XML tools refuse the file. Write &amp; (a script's a && b is "
                     "written a &amp;&amp; b).", base + i, base + i + 1)
            parts.append(seg[last:i])
            parts.append(_AMP)
            last = i + 1
        parts.append(seg[last:])
        return "".join(parts)

    depth = 0
    seen_root = False
    root_done = False
    for m in _TOL_TOKEN.finditer(text):
        g = m.lastgroup
        seg = m.group()
        if g == "sc":
            g = "start"
        if root_done:
            if m.group("start") is not None or m.group("end") is not None:
                if seg.strip():
                    note(f"Only one root element is allowed in XML: BehaviorTree.CPP reads the first, <root>, and "
                         f"ignores this one, but other XML tools refuse the file. Remove it.", m.start(), m.end())
                out.append(_blank(seg))
            else:
                out.append(seg)  # text after the root: tinyxml2 refuses it too, lxml says so
            continue
        if m.group("misc") is not None:
            out.append(seg)
        elif m.group("start") is not None:
            seen_root = True
            fixed = _QUOTED.sub(lambda q: amps(q.group().replace("<", _LT), m.start() + q.start(), "in an attribute value"), seg)
            for q in _QUOTED.finditer(seg):
                for j in [k.start() for k in re.finditer("<", q.group())]:
                    at = m.start() + q.start() + j
                    note("A '<' inside an attribute value is not allowed in XML; tinyxml2 (BehaviorTree.CPP's parser) "
                         "accepts it, but Groot2, editors and other XML tools refuse the file. Write &lt; "
                         "(a script's A < 2 is written A &lt; 2).", at, at + 1)
            out.append(fixed)
            if not m.group("sc"):
                depth += 1
        elif m.group("end") is not None:
            out.append(seg)
            depth -= 1
            if seen_root and depth <= 0:
                root_done = True
        elif m.group("lt") is not None:
            out.append(seg)
        else:  # text
            if not seen_root:
                if seg.strip() and seg.strip() != "\ufeff":
                    st = m.start() + len(seg) - len(seg.lstrip())
                    note("Text before the root element is not allowed in XML; tinyxml2 (BehaviorTree.CPP's parser) "
                         "skips it, but other XML tools refuse the file. Remove it, or put it in a comment <!-- -->.",
                         st, m.start() + len(seg.rstrip()))
                    out.append(_blank(seg))
                else:
                    out.append(seg)
            else:
                out.append(amps(seg, m.start(), "in text"))
    repaired = "".join(out)
    if len(repaired) != len(text):  # never: each repair keeps the length
        return Tolerated(text, [])
    return Tolerated(repaired, notes)
