"""The tree of a running BehaviorTree.CPP process, as its Groot2 publisher and its FileLogger2 log
describe it: BT.CPP's ``WriteTreeToXML(tree, add_metadata=true, ...)``, where every node carries its
``_uid`` and every ``<BehaviorTree>`` (one per SubTree instance, subtrees expanded) its ``_fullpath``.

``LiveTree.from_xml`` reads it into a node table (uid -> LiveNode); ``graph()`` nests it for the tree
view (each SubTree node holds its instance's tree); ``attach_ranges`` maps its nodes onto the tree
graph of an open XML file where the tree IDs and the node IDs match, so a live node reveals its
element. Another source (a Treewright simulation trace) builds the same table with ``from_paths``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from ..bt.document import EXPLICIT_TAGS, element_children, node_type
from ..bt.palette import RESERVED_ATTRS, builtins, models_from_tree_nodes_model
from ..bt.parse import parse_xml


class TreeXmlError(ValueError):
    """The tree XML of a log or a publisher that cannot be read; the message says why."""


@dataclass
class LiveNode:
    uid: int
    id: str  # the registered node ID (the tag, or ID= of an explicit form / SubTree)
    name: str  # the name attribute, else the ID (what BT.CPP's TreeNode::name() reports)
    category: str  # Action | Condition | Control | Decorator | SubTree | Unknown
    tree_id: str  # the <BehaviorTree ID> the node belongs to
    instance: str  # that tree's _fullpath ("" for the main tree)
    index: tuple[int, ...]  # child indices from the <BehaviorTree> element down to the node
    ports: dict[str, str] = field(default_factory=dict)
    children: list[int] = field(default_factory=list)
    subtree: str | None = None  # a SubTree node: the _fullpath of the instance it runs

    def label(self) -> dict:
        return {"uid": self.uid, "name": self.name, "id": self.id}


_UID_SUFFIX = re.compile(r"::\d+$")


def _subtree_name(fullpath: str) -> str:
    """A SubTree's instance name from its _fullpath ("a/b/nav" -> "nav"; BT.CPP writes "ID::uid" for an
    unnamed one)."""
    last = fullpath.rsplit("/", 1)[-1]
    return _UID_SUFFIX.sub("", last)


@dataclass
class LiveTree:
    xml: str
    nodes: dict[int, LiveNode]
    trees: list[tuple[str, str, int | None]]  # (tree ID, _fullpath, uid of its root node) in file order
    main: str | None = None

    # ---- reading -----------------------------------------------------------------------------
    @classmethod
    def from_xml(cls, xml: str) -> "LiveTree":
        parsed = parse_xml(xml)
        if parsed.root is None:
            raise TreeXmlError(f"the tree XML cannot be read: {parsed.problem.message if parsed.problem else 'empty'}")
        root = parsed.root
        models = dict(builtins("4"))
        for el in element_children(root):
            if el.tag == "TreeNodesModel":
                models.update({m.name: m for m in models_from_tree_nodes_model(el, "log")})
        nodes: dict[int, LiveNode] = {}
        trees: list[tuple[str, str, int | None]] = []

        def walk(el, tree_id: str, instance: str, index: tuple[int, ...]) -> int:
            raw = el.get("_uid")
            try:
                uid = int(raw)
            except (TypeError, ValueError):
                raise TreeXmlError(f"node <{el.tag}> in tree {tree_id!r} has no _uid (line {el.sourceline}): "
                                   "not the XML of a BehaviorTree.CPP publisher or log") from None
            if uid in nodes:
                raise TreeXmlError(f"two nodes with _uid {uid} (line {el.sourceline})")
            nid = (el.get("ID") or "SubTree") if el.tag == "SubTree" else (node_type(el) or el.tag)
            model = models.get(nid)
            category = "SubTree" if el.tag == "SubTree" else (model.category if model else
                                                              (el.tag if el.tag in EXPLICIT_TAGS else "Unknown"))
            sub = el.get("_fullpath") if el.tag == "SubTree" else None
            name = el.get("name") or (_subtree_name(sub) if sub else "") or nid
            ports = {k: v for k, v in el.attrib.items() if k not in RESERVED_ATTRS}
            node = LiveNode(uid, nid, name, category, tree_id, instance, index, ports, subtree=sub)
            nodes[uid] = node
            for k, c in enumerate(element_children(el)):
                node.children.append(walk(c, tree_id, instance, index + (k,)))
            return uid

        for el in element_children(root):
            if el.tag != "BehaviorTree":
                continue
            tid = el.get("ID") or ""
            path = el.get("_fullpath") or ""
            kids = element_children(el)
            trees.append((tid, path, walk(kids[0], tid, path, (0,)) if kids else None))
        if not nodes:
            raise TreeXmlError("the tree XML holds no node with a _uid: not the XML of a BehaviorTree.CPP publisher or log")
        main = next((t for t, p, _ in trees if p == ""), trees[0][0] if trees else None)
        return cls(xml, nodes, trees, main)

    @classmethod
    def from_paths(cls, events: list[dict]) -> "LiveTree":
        """The part of a tree that a Treewright simulation trace shows: nodes by uid, nested by their
        paths ("MainTree/Sequence[0]/MoveTo[1]"). Nodes that never ran are not in a trace."""
        nodes: dict[int, LiveNode] = {}
        by_path: dict[str, int] = {}
        roots: list[tuple[str, str, int | None]] = []
        for e in sorted(events, key=lambda e: str(e.get("path", "")).count("/")):
            try:
                uid = int(e["uid"])
            except (KeyError, TypeError, ValueError):
                continue
            path = str(e.get("path") or "")
            if uid in nodes or path in by_path:
                continue
            parts = path.split("/")
            index = tuple(int(m.group(1)) for p in parts[1:] if (m := re.search(r"\[(\d+)\]$", p)))
            nid = str(e.get("type") or "?")
            tree_id = str(e.get("tree_id") or parts[0])
            node = LiveNode(uid, nid, str(e.get("name") or nid), _category(nid), tree_id, "", index)
            nodes[uid] = node
            by_path[path] = uid
            parent = by_path.get("/".join(parts[:-1]))
            if parent is not None:
                nodes[parent].children.append(uid)
            else:
                roots.append((tree_id, "", uid))
        for n in nodes.values():
            n.children.sort(key=lambda u: nodes[u].index)
        return cls("", nodes, roots, roots[0][0] if roots else None)

    # ---- views -------------------------------------------------------------------------------
    def name_of(self, uid: int) -> str:
        n = self.nodes.get(uid)
        return n.name if n else f"#{uid}"

    def blackboard_names(self) -> list[str]:
        """The names the publisher's blackboard request takes: one per tree instance (BT.CPP 4.8 keys
        them by SubTree instance name or tree ID; later versions also by _fullpath)."""
        out: list[str] = []
        for tid, path, _ in self.trees:
            for n in (path, tid, _subtree_name(path) if path else ""):
                if n and n not in out:
                    out.append(n)
        return out

    def graph(self) -> dict:
        """{"main", "trees": [{"id", "children": [node]}]} with node = {uid, type, name, category, known,
        ports: [{name, value}], children}: the main tree with every SubTree's instance under it (and any
        tree not reached from it as its own entry)."""
        by_path = {p: r for _, p, r in self.trees}
        seen: set[int] = set()

        def conv(uid: int, depth: int = 0) -> dict:
            n = self.nodes[uid]
            seen.add(uid)
            kids = [conv(c, depth + 1) for c in n.children if c in self.nodes]
            if n.subtree is not None and depth < 256:
                r = by_path.get(n.subtree)
                if r is not None and r not in seen:
                    kids.append(conv(r, depth + 1))
            return {"uid": uid, "type": n.id, "name": n.name if n.name != n.id else None, "category": n.category,
                    "known": n.category != "Unknown", "ports": [{"name": k, "value": v, "direction": None}
                                                                for k, v in n.ports.items()], "children": kids}

        trees = []
        for tid, path, r in self.trees:
            if r is None or r in seen:
                continue
            trees.append({"id": tid if not path else f"{tid} ({path})", "children": [conv(r)]})
        return {"main": trees[0]["id"] if trees else None, "trees": trees, "wellFormed": True}


def _category(nid: str) -> str:
    m = builtins("4").get(nid)
    return m.category if m else "Action"


def attach_ranges(graph: dict, doc_graph: dict) -> int:
    """Give each node of a live ``graph`` the ``range`` of its element in an open file's tree graph
    (``ide.tree_graph`` with ranges) where they match: same tree ID, same child position, same node
    ID (a SubTree's instance maps onto the tree it runs). Returns how many nodes were mapped."""
    docs = {t.get("id"): t for t in doc_graph.get("trees", [])}
    count = 0

    def match(live: dict, doc: dict | None) -> None:
        nonlocal count
        if doc is not None and doc.get("type") == live.get("type"):
            if doc.get("range") is not None:
                live["range"] = doc["range"]
                count += 1
            dkids = list(doc.get("children") or [])
        else:
            dkids = []
        for k, c in enumerate(live.get("children") or []):
            if live.get("category") == "SubTree" and k == len(live["children"]) - 1:
                sub = docs.get(live.get("type"))
                match(c, (sub.get("children") or [None])[0] if sub else None)
            else:
                match(c, dkids[k] if k < len(dkids) else None)

    for t in graph.get("trees", []):
        tid = str(t.get("id") or "").split(" (", 1)[0]
        d = docs.get(tid)
        for k, c in enumerate(t.get("children") or []):
            match(c, (d.get("children") or [None])[k] if d and k < len(d.get("children") or []) else None)
    return count
