"""What the editor features know about one text: tolerant of broken XML.

While a person types, the document is not well-formed most of the time, so
every editor feature here reads the tolerant tag scanner of
:mod:`treewright.bt.scan` (which works on any text) rather than lxml's tree.
A :class:`Snapshot` holds the tags, the palette the text sees (the given one
plus the text's own ``<TreeNodesModel>``), the tree IDs and every blackboard
key use.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cached_property

from ..bt.document import EXPLICIT_TAGS
from ..bt.palette import CATEGORIES, DEFAULT_CHILDREN, PORT_TAGS, SCRIPT_ATTRS, NodeModel, Palette, PortModel
from ..bt.parse import TagPos, parse_xml
from ..bt.scan import scan_tags
from ..bt.text import Span, TextIndex

_KEY = re.compile(r"\{(@?[^{}\s]*)\}")
_SCRIPT_ASSIGN = re.compile(r"(@?[A-Za-z_][A-Za-z0-9_]*)\s*(?::=|\+=|-=|\*=|/=)")
#: tags that are structure, not nodes
STRUCTURE_TAGS = frozenset(["root", "BehaviorTree", "TreeNodesModel", "include"])


@dataclass(frozen=True)
class KeyUse:
    """One use of a blackboard key in the text."""

    key: str
    tag: int  # index into Snapshot.tags
    attr: str
    span: Span  # the key's text (inside the braces)
    writes: bool
    reads: bool


class Snapshot:
    def __init__(self, text: str, palette: Palette | None = None):
        self.text = text
        self.index = TextIndex(text)
        self.tags: list[TagPos] = scan_tags(text)
        self.base_palette = palette or Palette("4")

    @cached_property
    def parsed(self):
        """lxml's verdict on the text (well-formed or not); parsed only when asked."""
        return parse_xml(self.text)

    # ---- structure -------------------------------------------------------------------------
    def parent(self, i: int) -> int | None:
        return self.tags[i].parent

    def children(self, i: int) -> list[int]:
        return self._children.get(i, [])

    @cached_property
    def _children(self) -> dict[int | None, list[int]]:
        out: dict[int | None, list[int]] = {}
        for i, t in enumerate(self.tags):
            out.setdefault(t.parent, []).append(i)
        return out

    def ancestors(self, i: int):
        p = self.tags[i].parent
        while p is not None:
            yield p
            p = self.tags[p].parent

    def in_trees(self, i: int) -> bool:
        """Is tag i a node inside a <BehaviorTree>?"""
        return any(self.tags[a].name == "BehaviorTree" for a in self.ancestors(i))

    def in_models(self, i: int) -> bool:
        return any(self.tags[a].name == "TreeNodesModel" for a in self.ancestors(i))

    def tree_tags(self) -> list[int]:
        return [i for i, t in enumerate(self.tags) if t.name == "BehaviorTree"]

    @cached_property
    def tree_ids(self) -> dict[str, int]:
        """Tree ID -> tag index of its <BehaviorTree> (first one wins)."""
        out: dict[str, int] = {}
        for i in self.tree_tags():
            a = self.tags[i].attr("ID")
            if a is not None and a.value and a.value not in out:
                out[a.value] = i
        return out

    def tag_at(self, offset: int) -> int | None:
        """The innermost tag whose start tag contains offset."""
        best = None
        for i, t in enumerate(self.tags):
            if t.start > offset:
                break
            if t.start <= offset <= t.start_tag_end:
                best = i
        return best

    def enclosing(self, offset: int) -> int | None:
        """The innermost open element whose content holds offset."""
        best = None
        for i, t in enumerate(self.tags):
            if t.start >= offset:
                break
            if t.self_closing or t.start_tag_end > offset:
                continue
            if t.end_tag is None or t.end_tag.start >= offset:
                best = i
        return best

    # ---- models ------------------------------------------------------------------------------
    @cached_property
    def document_models(self) -> list[NodeModel]:
        """Models declared in the text's own <TreeNodesModel> (read tolerantly)."""
        out = []
        for i, t in enumerate(self.tags):
            if t.name not in CATEGORIES or t.parent is None or self.tags[t.parent].name != "TreeNodesModel":
                continue
            a = t.attr("ID") or t.attr("name")
            if a is None or not a.value:
                continue
            ports = {}
            desc = ""
            for c in self.children(i):
                ct = self.tags[c]
                if ct.name in PORT_TAGS:
                    n = ct.attr("name")
                    if n is None or not n.value:
                        continue
                    ty, df = ct.attr("type"), ct.attr("default")
                    text = ""
                    if ct.end_tag is not None:
                        text = self.text[ct.start_tag_end:ct.end_tag.start].strip()
                    req = ct.attr("required")
                    ports[n.value] = PortModel(n.value, PORT_TAGS[ct.name], ty.value if ty else None,
                                               df.value if df else None, text,
                                               required=req is not None and req.value.lower() == "true")
                elif ct.name in ("description", "MetadataFields") and ct.end_tag is not None:
                    desc = self.text[ct.start_tag_end:ct.end_tag.start].strip()
            out.append(NodeModel(a.value, t.name, ports, DEFAULT_CHILDREN[t.name], desc, "document", False))
        return out

    @cached_property
    def palette(self) -> Palette:
        models = self.document_models
        return self.base_palette.with_models(models) if models else self.base_palette

    def node_type(self, i: int) -> str:
        t = self.tags[i]
        if t.name in EXPLICIT_TAGS and t.name != "SubTree":
            a = t.attr("ID")
            return a.value if a else ""
        return t.name

    def model_of(self, i: int) -> NodeModel | None:
        """The model a node tag instantiates (SubTree: the tree's model when declared)."""
        t = self.tags[i]
        if t.name == "SubTree":
            a = t.attr("ID")
            sub = self.palette.get(a.value) if a and a.value else None
            base = self.palette.get("SubTree")
            if sub is not None and sub.category == "SubTree":
                ports = dict(base.ports) if base else {}
                ports.update(sub.ports)
                return NodeModel(sub.name, "SubTree", ports, (0, 0), sub.description, sub.source, False)
            return base
        return self.palette.get(self.node_type(i))

    def category(self, i: int) -> str | None:
        t = self.tags[i]
        if t.name in EXPLICIT_TAGS:
            return t.name
        m = self.model_of(i)
        return m.category if m else None

    # ---- blackboard --------------------------------------------------------------------------
    @cached_property
    def key_uses(self) -> list[KeyUse]:
        out: list[KeyUse] = []
        for i, t in enumerate(self.tags):
            if t.name in STRUCTURE_TAGS or t.name in PORT_TAGS or not self.in_trees(i):
                continue
            model = None
            model_done = False
            for a in t.attrs:
                if a.name in SCRIPT_ATTRS or (a.name == "code" and self.node_type(i) in ("Script", "ScriptCondition")):
                    for m in _SCRIPT_ASSIGN.finditer(a.value):
                        s = a.value_span.start + m.start(1)
                        out.append(KeyUse(m.group(1), i, a.name, Span(s, s + len(m.group(1))), True, False))
                    continue
                if not model_done:
                    model, model_done = self.model_of(i), True
                port = model.ports.get(a.name) if model else None
                if a.name == "output_key" and self.node_type(i) == "SetBlackboard" and a.value and "{" not in a.value:
                    s = a.value_span.start
                    out.append(KeyUse(a.value, i, a.name, Span(s, s + len(a.value)), True, False))
                    continue
                for m in _KEY.finditer(a.value):
                    key = m.group(1)
                    s = a.value_span.start + m.start(1)
                    if key == "=":
                        key = a.name
                    if not key:
                        continue
                    writes = bool(port and port.writes)
                    reads = bool(port and port.reads) or port is None
                    out.append(KeyUse(key, i, a.name, Span(s, s + len(m.group(1))), writes, reads))
        return out

    def keys(self) -> dict[str, list[KeyUse]]:
        out: dict[str, list[KeyUse]] = {}
        for u in self.key_uses:
            out.setdefault(u.key, []).append(u)
        return out
