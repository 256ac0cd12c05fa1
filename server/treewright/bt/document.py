"""A BehaviorTree.CPP document: its trees, models and the palette it sees."""
from __future__ import annotations

import os
import re
from dataclasses import dataclass

from lxml import etree

from ..cancel import checkpoint
from .files import FILES, read_regular
from .palette import Palette, models_from_tree_nodes_model
from .parse import ParsedXml, parse_xml
from .source import decode

EXPLICIT_TAGS = frozenset(["Action", "Condition", "Control", "Decorator", "SubTree"])
#: names and attributes that only BehaviorTree.CPP 3 knows: a file without BTCPP_format using them is a v3 file
V3_NODES = frozenset(
    ["SequenceStar", "SubTreePlus", "RetryUntilSuccesful", "FallbackStar",
     "BlackboardCheckInt", "BlackboardCheckDouble", "BlackboardCheckString", "BlackboardCheckBool"]
)
V3_ATTRS = frozenset(["__shared_blackboard", "__autoremap", "success_threshold", "failure_threshold"])


def is_element(node) -> bool:
    return isinstance(node.tag, str)


def element_children(el) -> list:
    return [c for c in el if isinstance(c.tag, str)]


def node_type(el) -> str:
    """The registered node name an element instantiates (explicit form: its ID)."""
    tag = el.tag
    if tag in EXPLICIT_TAGS and tag != "SubTree":
        return el.get("ID") or ""
    return tag


class Document:
    """Parsed text + trees + palette (built-ins, given models, in-document models)."""

    def __init__(self, text: str, palette: Palette | None = None, parsed: ParsedXml | None = None,
                 path: str | None = None, project=None):
        self.text = text
        self.path = path
        #: the trees other files register beside this one (treewright.bt.project.Project), or None
        self.project = project
        self.parsed = parsed or parse_xml(text)
        self.root = self.parsed.root
        base = palette or Palette("4")
        self.format = None
        self.trees: dict[str, object] = {}
        self.tree_elements: list = []
        self.models_elements: list = []
        if self.root is not None and self.root.tag == "root":
            self.format = self.root.get("BTCPP_format")
            for child in self.root:
                if not is_element(child):
                    continue
                if child.tag == "BehaviorTree":
                    self.tree_elements.append(child)
                    tid = child.get("ID")
                    if tid is not None and tid not in self.trees:
                        self.trees[tid] = child
                elif child.tag == "TreeNodesModel":
                    self.models_elements.append(child)
        self.v3_evidence = self._v3_evidence() if self.format is None else None
        fmt = self.effective_format
        #: <include> elements: (element, resolved path or None, problem or None)
        self.includes: list[tuple[object, str | None, str | None]] = []
        #: tree ID -> file, for trees that come from included files
        self.included_trees: dict[str, str] = {}
        #: tree ID -> the SubTree IDs it calls, for trees that come from included files (BT301 across files)
        self.included_calls: dict[str, tuple[str, ...]] = {}
        #: every file read for <include> (real paths, nested ones too): a change to one of them changes this check
        self.include_files: set[str] = set()
        included_models = self._load_includes() if self.root is not None else []
        doc_models = list(included_models)
        for t in self.models_elements:
            doc_models.extend(models_from_tree_nodes_model(t, "document"))
        self.palette = base.with_models(doc_models, fmt=fmt) if (doc_models or fmt != base.format) else base
        #: tree ID -> file, for trees of the project's other files (not those of this file or its includes)
        self.project_trees: dict[str, str] = {}
        self.project_calls: dict[str, tuple[str, ...]] = {}
        if project is not None:
            self.include_files.update(getattr(project, "files", ()))  # a sibling's change changes this check
            for tid, f in project.trees.items():
                if tid not in self.trees and tid not in self.included_trees:
                    self.project_trees[tid] = f
                    if tid in project.calls:
                        self.project_calls[tid] = project.calls[tid]
        # SubTree models (ports of a tree called through <SubTree>)
        self.subtree_models = {m.name: m for m in self.palette.user.values() if m.category == "SubTree"}

    @property
    def effective_format(self) -> str:
        """'3' for v3 files (BTCPP_format="3", or no attribute and v3-only names), else '4'."""
        if self.format == "3" or (self.format is None and self.v3_evidence is not None):
            return "3"
        return "4"

    def _v3_evidence(self):
        """(element, reason) showing a file without BTCPP_format is written for v3, or None."""
        for tree in self.tree_elements:
            for el in tree.iter(etree.Element):
                t = node_type(el)
                if t in V3_NODES:
                    return el, f"it uses {t}"
                for a in el.attrib:
                    if a in V3_ATTRS:
                        return el, f"it uses the v3 attribute {a}"
        return None

    def knows_tree(self, tid: str) -> bool:
        """Is tid a tree of this file, of a file it includes, or of the project's other files?"""
        return tid in self.trees or tid in self.included_trees or tid in self.project_trees

    @property
    def caller_chooses(self) -> bool:
        """May the program pick the tree to create (a project registers this file beside others)?"""
        return self.project is not None and getattr(self.project, "caller_chooses", False)

    @property
    def ok(self) -> bool:
        return self.root is not None

    @property
    def main_tree_id(self) -> str | None:
        if self.root is None:
            return None
        m = self.root.get("main_tree_to_execute")
        if m:
            return m
        if len(self.tree_elements) == 1:
            return self.tree_elements[0].get("ID") or ""
        return None

    def _load_includes(self, max_files: int = 64) -> list:
        """Read <include path="..."/> files (relative to this file), recursively, for their trees and models.

        Only regular files of at most 20 MiB are read (a FIFO or device is reported, never waited on), and
        what each file holds is cached until it changes (treewright.bt.files)."""
        models = []
        seen = {os.path.realpath(self.path)} if self.path else set()
        todo = [(c.get("path"), c.get("ros_pkg"), c, os.path.dirname(os.path.realpath(self.path)) if self.path else None, True)
                for c in self.root if is_element(c) and c.tag == "include"]
        while todo and len(seen) < max_files:
            checkpoint()
            rel, ros_pkg, el, base, top = todo.pop(0)
            problem, full = None, None
            if not rel:
                problem = '<include> needs path="file.xml"'
            elif ros_pkg:
                problem = f'ros_pkg="{ros_pkg}" cannot be resolved outside ROS'
            elif base is None and not os.path.isabs(rel):
                problem = "the including file is not saved, so the relative path cannot be resolved"
            else:
                full = os.path.realpath(os.path.join(base or "", rel))
                if full in seen:
                    full = None if top else full
                else:
                    seen.add(full)
                    try:
                        inc = read_included(full)
                    except OSError as e:
                        problem = f"cannot read {rel}: {e.strerror or e}"
                    else:
                        self.include_files.add(full)
                        if inc.problem:
                            problem = f"{rel}{inc.problem}"
                        for tid in inc.trees:
                            self.included_trees.setdefault(tid, full)
                        for tid, callees in inc.calls:
                            if self.included_trees.get(tid) == full:
                                self.included_calls.setdefault(tid, callees)
                        models.extend(inc.models)
                        todo.extend((p, r, None, os.path.dirname(full), False) for p, r in inc.includes)
            if top:
                self.includes.append((el, full, problem))
        return models

    def nodes(self):
        """(element, tree element) for every node inside every BehaviorTree."""
        for tree in self.tree_elements:
            for el in tree.iter(etree.Element):
                if el is not tree:
                    yield el, tree

    def span(self, el):
        return self.parsed.element_span(el)


@dataclass(frozen=True)
class IncludedFile:
    """What a document takes from a file it includes (cached per file version, see read_included)."""

    trees: tuple[str, ...]  # IDs of its <BehaviorTree> elements
    models: tuple  # NodeModels of its <TreeNodesModel>
    includes: tuple[tuple[str | None, str | None], ...]  # (path, ros_pkg) of its own <include> elements
    problem: str | None = None  # appended to the include's path in BT018: never text of the file itself
    calls: tuple[tuple[str, tuple[str, ...]], ...] = ()  # (tree ID, the SubTree IDs it calls), per tree


def _problem_of_parse(src, sub) -> str | None:
    """Why an included file gives nothing, in words that quote none of its content (only a position)."""
    if src.problem:
        return f": {src.problem}"
    if sub.root is not None:
        if src.declared:  # read as UTF-8 all the same, so its trees still count
            return (": its XML declaration names an encoding the file is not in (or no text encoding at all); "
                    'it is read as UTF-8, as BehaviorTree.CPP reads it: declare encoding="UTF-8"')
        return None
    p = sub.problem
    what = {"BT001": "is not well-formed XML", "BT002": "holds a DOCTYPE or ENTITY declaration, which is never loaded",
            "BT004": "nests deeper than 256 levels", "BT005": "is larger than 20 MiB"}.get(p.code, "cannot be read as XML")
    line, col = sub.index.position(p.span.start)
    return f" {what} (line {line + 1}, column {col + 1})"


def _read_included(full: str) -> IncludedFile:
    data = read_regular(full)
    try:
        src = decode(data)
    except Exception as e:  # an encoding Python has but that is not text (base64, zlib, ...)
        return IncludedFile((), (), (), f": its encoding cannot be read ({type(e).__name__})")
    sub = parse_xml(src.text)
    problem = _problem_of_parse(src, sub)
    trees, models, includes, calls = [], [], [], []
    if sub.root is not None and not src.problem:
        for c in sub.root:
            if not is_element(c):
                continue
            if c.tag == "BehaviorTree" and c.get("ID"):
                trees.append(c.get("ID"))
                callees = tuple(dict.fromkeys(s.get("ID") for s in c.iter("SubTree", "SubTreePlus") if s.get("ID")))
                if callees:
                    calls.append((c.get("ID"), callees))
            elif c.tag == "TreeNodesModel":
                models.extend(models_from_tree_nodes_model(c, full))
            elif c.tag == "include":
                includes.append((c.get("path"), c.get("ros_pkg")))
    return IncludedFile(tuple(trees), tuple(models), tuple(includes), problem, tuple(calls))


def read_included(full: str) -> IncludedFile:
    """The trees, models and includes of an included file; cached until the file changes. Raises OSError
    (FIFO, device, directory, over 20 MiB, missing) with a clear strerror."""
    return FILES.get(full, _read_included, "include")


#: what may come before the root element: whitespace, a BOM, comments, PIs (the XML declaration) and a
#: DOCTYPE (BT002 refuses it, but the file is still a behavior tree the editor should say that about)
_PROLOG = re.compile(r"(?:[\s\ufeff]+|<!--.*?(?:-->|\Z)|<\?.*?(?:\?>|\Z)|<!DOCTYPE(?:[^\[>]|\[.*?(?:\]|\Z))*(?:>|\Z))*", re.S)
_ROOT_START = re.compile(r"<root(?=[\s/>]|\Z)", re.I)


def is_bt_document(text: str) -> bool:
    """Cheap test: is this XML text a BehaviorTree.CPP file (root <root> with BT children)? As the CLI
    checks any file it is given, the editor serves the same files: a BOM, an XML declaration, comments or a
    DOCTYPE may come first, and <Root> (any case) counts, so BT002 and BT010 are shown there too."""
    head = text[:20000]
    m = _PROLOG.match(head)
    if not _ROOT_START.match(head, m.end()):
        return False
    return "<BehaviorTree" in text or "<TreeNodesModel" in text or "<include" in text  # a file of includes only
