"""What the editor features know about one text: tolerant of broken XML.

While a person types, the document is not well-formed most of the time, so
every editor feature here reads the tolerant tag scanner of
:mod:`treewright.bt.scan` (which works on any text) rather than lxml's tree.
A :class:`Snapshot` holds the tags, the palette the text sees (the given one
plus the text's own ``<TreeNodesModel>``), the tree IDs and every blackboard
key use. What BehaviorTree.CPP means is the validator's: the text's own models
are read by ``bt.palette`` (from the scan's elements, ``bt.scan.ScannedElement``),
a port value's key by ``bt.keys``, a script's assignments by ``bt.script``'s tokenizer.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from ..bt.document import EXPLICIT_TAGS
from ..bt.keys import runtime_key
from ..bt.palette import PORT_TAGS, SCRIPT_ATTRS, NodeModel, Palette, models_from_tree_nodes_model
from ..bt.parse import TagPos, parse_xml
from ..bt.scan import ScannedElement, children_of, scan_tags
from ..bt.script import tokenize
from ..bt.text import Span, TextIndex

#: the operators of a script that write the entry on their left (BehaviorTree.CPP's Assignment)
_ASSIGN_OPS = frozenset([":=", "=", "+=", "-=", "*=", "/="])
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
        return children_of(self.tags)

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
        """Models declared in the text's own <TreeNodesModel>s, read by the validator's reader
        (bt.palette.models_from_tree_nodes_model) from what the tolerant scan finds, well-formed or not."""
        out: list[NodeModel] = []
        for i, t in enumerate(self.tags):
            if t.name == "TreeNodesModel":
                out.extend(models_from_tree_nodes_model(ScannedElement(self.text, self.tags, i, self._children),
                                                        "document"))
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
                    out.extend(self._script_writes(i, a))
                    continue
                if not model_done:
                    model, model_done = self.model_of(i), True
                port = model.ports.get(a.name) if model else None
                if a.name == "output_key" and self.node_type(i) == "SetBlackboard" and a.value and "{" not in a.value:
                    s = a.value_span.start
                    out.append(KeyUse(a.value, i, a.name, Span(s, s + len(a.value)), True, False))
                    continue
                v = a.value
                key = runtime_key(v) if "{" in v else None  # the entry BehaviorTree.CPP reads, as the validator
                if key is None or key in ("", "@"):        # follows it ('{}', '{@}', 'a {b}': literals)
                    continue
                if key == "=":
                    key = a.name
                s = a.value_span.start + len(v) - len(v.lstrip(" ")) + 1  # the text between the braces
                e = a.value_span.start + len(v.rstrip(" ")) - 1
                writes = bool(port and port.writes)
                reads = bool(port and port.reads) or port is None
                out.append(KeyUse(key, i, a.name, Span(s, e), writes, reads))
        return out

    @staticmethod
    def _script_writes(i: int, a) -> list[KeyUse]:
        """The entries a script attribute assigns (name, then :=, =, +=, ...), found by the script language's
        own tokenizer, which reads any text (a script being typed too)."""
        out = []
        toks = tokenize(a.value)
        for t, nxt in zip(toks, toks[1:]):
            if t.kind == "ident" and nxt.kind == "op" and nxt.text in _ASSIGN_OPS:
                s = a.value_span.start + t.pos
                out.append(KeyUse(t.text.lstrip("@") or t.text, i, a.name, Span(s, s + len(t.text)), True, False))
        return out

    def keys(self) -> dict[str, list[KeyUse]]:
        out: dict[str, list[KeyUse]] = {}
        for u in self.key_uses:
            out.setdefault(u.key, []).append(u)
        return out
