"""Editor features over a Snapshot: completion, hover, symbols, definitions,
the tree graph for the tree view, and the comments the commands read.

Everything here works in character offsets and returns plain data; the
language server (``treewright.lsp``) turns it into LSP types.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from ..bt.document import EXPLICIT_TAGS
from ..bt.palette import CATEGORIES, PORT_TAGS, RESERVED_ATTRS, SCRIPT_ATTRS, NodeModel, PortModel
from ..bt.text import Span
from ..taskdir import is_id, task_from_text
from .snapshot import STRUCTURE_TAGS, Snapshot

# ---------------------------------------------------------------------------------------------
# where the cursor is


@dataclass
class CursorContext:
    kind: str  # tag_name | attr_name | attr_value | content | none
    parent: int | None = None  # element a new child would go into (tag_name, content)
    tag: int | None = None  # the complete tag under the cursor, when it is in the scan
    tag_name: str = ""  # the name of the tag being edited (attr_name, attr_value)
    attr: str = ""  # attr_value: the attribute's name
    present: tuple[str, ...] = ()  # attributes already on the tag
    replace: Span = Span(0, 0)  # the typed prefix the completion replaces


_ATTR_DONE = re.compile(r"\s*([^\s=/>\"']+)\s*=\s*(?:\"[^\"]*\"|'[^']*')")
_ATTR_NAME = re.compile(r"\s+([^\s=/>\"']*)")
_ATTR_VALUE = re.compile(r"\s*([^\s=/>\"']+)\s*=\s*([\"'])([^\"']*)")
_WORD_BACK = re.compile(r"[A-Za-z0-9_]*$")


def in_comment(text: str, offset: int) -> bool:
    c = text.rfind("<!--", 0, offset)
    return c >= 0 and text.find("-->", c + 4, offset) < 0


def cursor_context(snap: Snapshot, offset: int) -> CursorContext:
    text = snap.text
    offset = max(0, min(offset, len(text)))
    if in_comment(text, offset):
        return CursorContext("none")
    lt = text.rfind("<", 0, offset)
    gt = text.rfind(">", 0, offset)
    if lt <= gt:  # in content
        m = _WORD_BACK.search(text, 0, offset)
        start = offset - len(m.group()) if m else offset
        return CursorContext("content", parent=snap.enclosing(offset), replace=Span(start, offset))
    frag = text[lt:offset]
    if frag.startswith(("</", "<!", "<?")):
        return CursorContext("none")
    m = re.fullmatch(r"<([^\s/>!?<\"'=]*)", frag)
    if m:
        return CursorContext("tag_name", parent=snap.enclosing(lt), replace=Span(lt + 1, offset))
    name = re.match(r"<([^\s/>\"'=]+)", frag)
    if not name:
        return CursorContext("none")
    tag = next((i for i, t in enumerate(snap.tags) if t.start == lt), None)
    rest_start = name.end()
    pos = rest_start
    present = []
    while True:
        a = _ATTR_DONE.match(frag, pos)
        if not a:
            break
        present.append(a.group(1))
        pos = a.end()
    if tag is not None:
        present = [a.name for a in snap.tags[tag].attrs]
    remainder = frag[pos:]
    common = dict(tag=tag, tag_name=name.group(1), parent=snap.enclosing(lt))
    m = _ATTR_NAME.fullmatch(remainder)
    if m:
        typed = m.group(1)
        return CursorContext("attr_name", present=tuple(p for p in present if p != typed),
                             replace=Span(offset - len(typed), offset), **common)
    m = _ATTR_VALUE.fullmatch(remainder)
    if m:
        return CursorContext("attr_value", attr=m.group(1), present=tuple(present),
                             replace=Span(offset - len(m.group(3)), offset), **common)
    return CursorContext("none", **common)


# ---------------------------------------------------------------------------------------------
# completion


@dataclass
class Completion:
    label: str
    kind: str  # node | subtree | structure | port | attribute | key | value | tree
    detail: str
    insert_text: str
    replace: Span
    documentation: str = ""  # markdown
    snippet: bool = False
    sort: str = ""
    filter_text: str | None = None


def _snippet_escape(s: str) -> str:
    return s.replace("\\", "\\\\").replace("$", "\\$").replace("}", "\\}")


def is_required(p: PortModel) -> bool:
    """Must be written in the XML (built-ins: no default; palettes: required="true")."""
    return p.required


def required_ports(model: NodeModel) -> list[PortModel]:
    return [p for p in model.ports.values() if is_required(p)]


def node_insert_text(model: NodeModel, with_lt: bool) -> str:
    """A snippet that writes a node with its required ports as placeholders."""
    parts = []
    n = 1
    for p in required_ports(model):
        parts.append(f' {p.name}="${{{n}}}"')
        n += 1
    lo, hi = model.children
    head = ("<" if with_lt else "") + model.name + "".join(parts)
    if hi == 0:
        return head + "/>$0"
    return head + f">\n\t$0\n</{model.name}>"


def port_line(p: PortModel) -> str:
    ty = f": {p.type}" if p.type else ""
    df = f" = `{p.default}`" if p.default is not None else (" (required)" if is_required(p) else "")
    desc = f" — {p.description}" if p.description else ""
    return f"- `{p.name}`{ty} ({p.direction}){df}{desc}"


def children_rule(model: NodeModel) -> str:
    lo, hi = model.children
    if hi == 0:
        return "no children"
    if hi is None:
        return f"{lo} or more children"
    if lo == hi:
        return f"exactly {lo} child" + ("" if lo == 1 else "ren")
    return f"{lo} to {hi} children"


def model_markdown(model: NodeModel) -> str:
    where = "built-in" if model.builtin else ("declared in this file" if model.source == "document" else f"palette `{model.source}`")
    lines = [f"**{model.name}** — {model.category} ({where}), {children_rule(model)}"]
    if model.description:
        lines += ["", model.description]
    if model.ports:
        lines += ["", "Ports:"] + [port_line(p) for p in model.ports.values()]
    return "\n".join(lines)


def _node_items(snap: Snapshot, ctx: CursorContext, with_lt: bool) -> list[Completion]:
    out = []
    own_tree = None
    if ctx.parent is not None:
        for a in [ctx.parent, *snap.ancestors(ctx.parent)]:
            if snap.tags[a].name == "BehaviorTree":
                idattr = snap.tags[a].attr("ID")
                own_tree = idattr.value if idattr else None
                break
    for model in snap.palette.nodes.values():
        if model.category == "SubTree":
            continue
        out.append(Completion(
            model.name, "node", f"{model.category} · {'built-in' if model.builtin else model.source}",
            node_insert_text(model, with_lt), ctx.replace, model_markdown(model), True,
            ("1" if not model.builtin else "2") + model.name,
            ("<" if with_lt else "") + model.name,
        ))
    for tid in snap.tree_ids:
        if tid == own_tree:
            continue
        out.append(Completion(
            f"SubTree {tid}", "subtree", "SubTree · a tree in this file",
            ("<" if with_lt else "") + f'SubTree ID="{_snippet_escape(tid)}"$1/>$0', ctx.replace,
            f"Calls the tree **{tid}** defined in this file.", True, "0" + tid,
            ("<" if with_lt else "") + "SubTree " + tid,
        ))
    return out


def _structure_items(names: list[tuple[str, str, str]], ctx: CursorContext, with_lt: bool) -> list[Completion]:
    lt = "<" if with_lt else ""
    return [Completion(label, "structure", detail, lt + body, ctx.replace, "", True, f"0{k}", lt + label)
            for k, (label, detail, body) in enumerate(names)]


def _child_items(snap: Snapshot, ctx: CursorContext, with_lt: bool) -> list[Completion]:
    p = ctx.parent
    if p is None:
        if any(t.name == "root" for t in snap.tags):
            return []
        return _structure_items([("root", "BehaviorTree.CPP document",
                                  'root BTCPP_format="4" main_tree_to_execute="${1:MainTree}">\n'
                                  '\t<BehaviorTree ID="${1:MainTree}">\n\t\t$0\n\t</BehaviorTree>\n</root>')], ctx, with_lt)
    pt = snap.tags[p]
    if pt.name == "root":
        return _structure_items([
            ("BehaviorTree", "a tree", 'BehaviorTree ID="${1:Tree}">\n\t$0\n</BehaviorTree>'),
            ("TreeNodesModel", "node models (palette)", "TreeNodesModel>\n\t$0\n</TreeNodesModel>"),
        ], ctx, with_lt)
    if pt.name == "TreeNodesModel":
        return _structure_items([(c, f"declare a {c} model", f'{c} ID="${{1:Name}}">\n\t$0\n</{c}>')
                                 for c in CATEGORIES], ctx, with_lt)
    if pt.name in CATEGORIES and snap.in_models(p):
        return _structure_items([(t, f"{d} port", f'{t} name="${{1:name}}" type="${{2:std::string}}"/>$0')
                                 for t, d in PORT_TAGS.items()], ctx, with_lt)
    if pt.name == "BehaviorTree" or snap.in_trees(p):
        if pt.name != "BehaviorTree":
            model = snap.model_of(p)
            if model is not None and model.children[1] == 0:
                return []  # a leaf takes no children
        return _node_items(snap, ctx, with_lt)
    return []


def _attr_items(snap: Snapshot, ctx: CursorContext) -> list[Completion]:
    name = ctx.tag_name
    present = set(ctx.present)
    out: list[Completion] = []

    def attr(label, detail, doc="", sort="5"):
        if label not in present:
            out.append(Completion(label, "attribute", detail, f'{label}="$1"$0', ctx.replace, doc, True, sort + label))

    if name == "root":
        attr("BTCPP_format", "file format: 4", sort="0")
        attr("main_tree_to_execute", "the tree to run", sort="0")
        return out
    if name == "BehaviorTree":
        attr("ID", "the tree's name", sort="0")
        return out
    if name in PORT_TAGS:
        for a in ("name", "type", "default"):
            attr(a, f"port {a}", sort="0")
        return out
    if name in CATEGORIES and ctx.parent is not None and snap.tags[ctx.parent].name == "TreeNodesModel":
        attr("ID", "the node's registered name", sort="0")
        return out
    if name in STRUCTURE_TAGS:
        return out
    model = _model_for(snap, ctx)
    if name in EXPLICIT_TAGS:
        attr("ID", "the registered node name" if name != "SubTree" else "the tree to call", sort="0")
    if model is not None:
        for p in model.ports.values():
            if p.name in present or p.name == "ID":
                continue
            ty = p.type or "any type"
            df = f" = {p.default}" if p.default is not None else (" (required)" if is_required(p) else "")
            out.append(Completion(
                p.name, "port", f"{p.direction} port · {ty}{df}",
                f'{p.name}="${{1:{_snippet_escape(p.default or "")}}}"$0', ctx.replace,
                port_line(p), True, ("0" if is_required(p) else "1") + p.name,
            ))
    for r in sorted(RESERVED_ATTRS - {"ID", "_uid", "_fullpath"}):
        if name != "SubTree" and r == "_autoremap":
            continue
        attr(r, "script (precondition/postcondition)" if r in SCRIPT_ATTRS else "node attribute", sort="8")
    return out


def _model_for(snap: Snapshot, ctx: CursorContext) -> NodeModel | None:
    if ctx.tag is not None:
        return snap.model_of(ctx.tag)
    name = ctx.tag_name
    if name in EXPLICIT_TAGS:
        return None if name != "SubTree" else snap.palette.get("SubTree")
    return snap.palette.get(name)


def _value_items(snap: Snapshot, ctx: CursorContext) -> list[Completion]:
    out: list[Completion] = []
    name, attr = ctx.tag_name, ctx.attr
    if (name == "SubTree" and attr == "ID") or (name == "root" and attr == "main_tree_to_execute"):
        for tid in snap.tree_ids:
            out.append(Completion(tid, "tree", "a tree in this file", tid, ctx.replace, sort="0" + tid))
        return out
    if name in EXPLICIT_TAGS and attr == "ID":
        for m in snap.palette.nodes.values():
            if m.category == name:
                out.append(Completion(m.name, "node", f"{m.category}", m.name, ctx.replace, model_markdown(m), sort="0" + m.name))
        return out
    if name in STRUCTURE_TAGS or name in PORT_TAGS:
        return out
    model = _model_for(snap, ctx)
    port = model.ports.get(attr) if model else None
    if port is not None and port.default is not None:
        out.append(Completion(port.default, "value", "the port's default", port.default, ctx.replace, sort="0"))
    if port is not None and (port.type or "").lower() in ("bool", "boolean"):
        for v in ("true", "false"):
            out.append(Completion(v, "value", "bool", v, ctx.replace, sort="1" + v))
    for key, uses in snap.keys().items():
        writers = [u for u in uses if u.writes]
        where = writers[0] if writers else uses[0]
        line = snap.index.position(where.span.start)[0] + 1
        verb = "written" if writers else "used"
        label = "{" + key + "}"
        out.append(Completion(label, "key", f"blackboard key · {verb} by {snap.node_type(where.tag) or snap.tags[where.tag].name} (line {line})",
                              label, ctx.replace, f"Blackboard key `{key}`: {len(uses)} use(s) in this file.", sort="2" + key,
                              filter_text=label))
    return out


def complete(snap: Snapshot, offset: int) -> list[Completion]:
    ctx = cursor_context(snap, offset)
    if ctx.kind == "tag_name":
        return _child_items(snap, ctx, with_lt=False)
    if ctx.kind == "content":
        return _child_items(snap, ctx, with_lt=True)
    if ctx.kind == "attr_name":
        return _attr_items(snap, ctx)
    if ctx.kind == "attr_value":
        return _value_items(snap, ctx)
    return []


# ---------------------------------------------------------------------------------------------
# hover and definition


def _key_at(snap: Snapshot, offset: int):
    for u in snap.key_uses:
        if u.span.start - 1 <= offset <= u.span.end + 1:
            return u
    return None


def hover(snap: Snapshot, offset: int) -> tuple[str, Span] | None:
    """Markdown and the range it describes, or None."""
    i = snap.tag_at(offset)
    if i is None:
        return None
    t = snap.tags[i]
    if t.name_span.start <= offset <= t.name_span.end:
        if t.name in STRUCTURE_TAGS or t.name in PORT_TAGS or (t.name in CATEGORIES and snap.in_models(i)):
            if t.name in CATEGORIES:  # a model declaration: describe the declared node
                a = t.attr("ID")
                m = snap.palette.get(a.value) if a else None
                return (model_markdown(m), t.name_span) if m else None
            if t.name == "BehaviorTree":
                a = t.attr("ID")
                return (f"**BehaviorTree** `{a.value if a else '?'}`: holds exactly one child node.", t.name_span)
            return None
        m = snap.model_of(i)
        if m is None:
            nt = snap.node_type(i)
            return (f"**{nt}**: not a built-in node and not in any loaded palette.", t.name_span)
        md = model_markdown(m)
        if t.name == "SubTree":
            a = t.attr("ID")
            if a and a.value in snap.tree_ids:
                md = f"**SubTree** calling tree `{a.value}` (line {snap.index.position(snap.tags[snap.tree_ids[a.value]].start)[0] + 1})\n\n" + md
        return md, t.name_span
    for a in t.attrs:
        if a.name_span.start <= offset <= a.name_span.end:
            m = snap.model_of(i) if t.name not in STRUCTURE_TAGS else None
            p = m.ports.get(a.name) if m else None
            if p is not None:
                return f"Port of **{m.name}**\n\n" + port_line(p), a.name_span
            if a.name in RESERVED_ATTRS:
                return f"`{a.name}`: an attribute every BehaviorTree.CPP node accepts.", a.name_span
            return None
        if a.value_span.start <= offset <= a.value_span.end:
            u = _key_at(snap, offset)
            if u is not None:
                uses = snap.keys()[u.key]
                rows = []
                for x in uses[:12]:
                    line = snap.index.position(x.span.start)[0] + 1
                    role = "writes" if x.writes else ("reads" if x.reads else "uses")
                    rows.append(f"- line {line}: `{snap.node_type(x.tag) or snap.tags[x.tag].name}` {role} it (`{x.attr}`)")
                return f"Blackboard key **{u.key}**\n\n" + "\n".join(rows), u.span
            if t.name == "SubTree" and a.name == "ID" and a.value in snap.tree_ids:
                line = snap.index.position(snap.tags[snap.tree_ids[a.value]].start)[0] + 1
                return f"Tree **{a.value}**, defined at line {line}.", a.value_span
    return None


def definition(snap: Snapshot, offset: int) -> list[Span]:
    """Where the thing at offset is defined (in this text)."""
    i = snap.tag_at(offset)
    if i is not None:
        t = snap.tags[i]
        a = t.attr("ID")
        on_name = t.name_span.start <= offset <= t.name_span.end
        on_id = a is not None and a.value_span.start <= offset <= a.value_span.end
        if t.name == "SubTree" and a is not None and (on_name or on_id) and a.value in snap.tree_ids:
            return [snap.tags[snap.tree_ids[a.value]].span]
        if on_name or (on_id and t.name in EXPLICIT_TAGS):
            m = snap.model_of(i)
            if m is not None and m.source == "document":
                for j, d in enumerate(snap.tags):
                    da = d.attr("ID")
                    if d.name == m.category and da is not None and da.value == m.name and snap.in_models(j):
                        return [d.span]
    u = _key_at(snap, offset)
    if u is not None:
        uses = snap.keys()[u.key]
        writers = [x.span for x in uses if x.writes]
        return writers or [uses[0].span]
    return []


# ---------------------------------------------------------------------------------------------
# outline and graph


@dataclass
class Symbol:
    name: str
    detail: str
    kind: str  # tree | models | model | control | decorator | action | condition | subtree | node
    span: Span
    selection: Span
    children: list["Symbol"] = field(default_factory=list)


#: the most outline entries, and tree-graph nodes, answered for one text (a 20 MB file holds a million nodes)
MAX_SYMBOLS = 10000
MAX_GRAPH_NODES = 10000
#: nesting below this is left out of the outline and the graph (BehaviorTree.CPP's own depth limit)
MAX_NESTING = 256


class _Budget:
    """How many more entries may be made; `cut` once one was refused."""

    def __init__(self, n: int):
        self.left, self.cut = n, False

    def take(self) -> bool:
        if self.left <= 0:
            self.cut = True
            return False
        self.left -= 1
        return True


def _node_symbol(snap: Snapshot, i: int, budget: _Budget, depth: int = 1) -> Symbol:
    t = snap.tags[i]
    nt = snap.node_type(i) or t.name
    cat = snap.category(i)
    n = t.attr("name")
    detail = (n.value if n else "")
    if t.name == "SubTree":
        a = t.attr("ID")
        nt = f"SubTree {a.value if a else ''}".strip()
    kids = []
    if depth < MAX_NESTING:
        for c in snap.children(i):
            if snap.tags[c].name in PORT_TAGS:
                continue
            if not budget.take():
                break
            kids.append(_node_symbol(snap, c, budget, depth + 1))
    elif snap.children(i):
        budget.cut = True
    return Symbol(nt, detail, (cat or "node").lower(), t.span, t.name_span, kids)


def symbols(snap: Snapshot, limit: int = MAX_SYMBOLS) -> list[Symbol]:
    """The outline: trees and their nodes, model declarations. At most `limit` entries; when some were left
    out, a last entry says so."""
    out = []
    budget = _Budget(limit)
    for i, t in enumerate(snap.tags):
        if t.name == "BehaviorTree":
            if not budget.take():
                break
            a = t.attr("ID")
            kids = []
            for c in snap.children(i):
                if not budget.take():
                    break
                kids.append(_node_symbol(snap, c, budget))
            out.append(Symbol(a.value if a and a.value else "(tree without ID)", "BehaviorTree", "tree", t.span,
                              a.value_span if a else t.name_span, kids))
        elif t.name == "TreeNodesModel":
            if not budget.take():
                break
            kids = []
            for c in snap.children(i):
                ct = snap.tags[c]
                ca = ct.attr("ID")
                if ct.name in CATEGORIES:
                    if not budget.take():
                        break
                    kids.append(Symbol(ca.value if ca else ct.name, ct.name, "model", ct.span, ct.name_span, []))
            out.append(Symbol("TreeNodesModel", f"{len(kids)} models", "models", t.span, t.name_span, kids))
    if budget.cut:
        end = Span(len(snap.text), len(snap.text))
        out.append(Symbol(f"(outline cut at {limit} entries)", "the file has more nodes than the outline shows",
                          "node", end, end, []))
    return out


def _graph_node(snap: Snapshot, i: int, budget: _Budget, depth: int = 1) -> dict:
    t = snap.tags[i]
    m = snap.model_of(i)
    ports = []
    for a in t.attrs:
        if a.name in ("ID",) and t.name in EXPLICIT_TAGS:
            continue
        if a.name == "name":
            continue
        p = m.ports.get(a.name) if m else None
        ports.append({"name": a.name, "value": a.value, "direction": p.direction if p else None})
    n = t.attr("name")
    typ = snap.node_type(i) or t.name
    if t.name == "SubTree":
        a = t.attr("ID")
        typ = a.value if a else "SubTree"
    children = []
    if depth < MAX_NESTING:
        for c in snap.children(i):
            if not budget.take():
                break
            children.append(_graph_node(snap, c, budget, depth + 1))
    elif snap.children(i):
        budget.cut = True
    return {
        "type": typ,
        "name": n.value if n else None,
        "category": snap.category(i) or "Unknown",
        "known": m is not None,
        "ports": ports,
        "span": (t.start, t.end),
        "children": children,
    }


def tree_graph(snap: Snapshot, limit: int = MAX_GRAPH_NODES) -> dict:
    """The trees as nested nodes for the tree view (spans are offsets); at most `limit` nodes, and
    "truncated" says whether some were left out."""
    trees = []
    budget = _Budget(limit)
    for i, t in enumerate(snap.tags):
        if t.name != "BehaviorTree":
            continue
        if not budget.take():
            break
        a = t.attr("ID")
        children = []
        for c in snap.children(i):
            if not budget.take():
                break
            children.append(_graph_node(snap, c, budget))
        trees.append({"id": a.value if a else None, "span": (t.start, t.end), "children": children})
    main = None
    for t in snap.tags:
        if t.name == "root":
            a = t.attr("main_tree_to_execute")
            main = a.value if a else None
            break
    if main is None and len(trees) == 1:
        main = trees[0]["id"]
    return {"main": main, "trees": trees, "wellFormed": snap.parsed.root is not None, "truncated": budget.cut}


# ---------------------------------------------------------------------------------------------
# comments the commands read

_GENERATE = re.compile(r"<!--\s*Generate\s*:\s*(.*?)\s*-->", re.S | re.I)


def generate_comment(text: str, offset: int) -> tuple[str, int] | None:
    """(description, insertion offset) of the `<!-- Generate: ... -->` comment at the cursor.

    "At the cursor": the comment contains the offset or ends on the cursor's line. The tree goes on
    the line after the comment."""
    line_start = text.rfind("\n", 0, offset) + 1
    line_end = text.find("\n", offset)
    line_end = len(text) if line_end < 0 else line_end
    for m in _GENERATE.finditer(text):
        if m.start() <= offset <= m.end() or (line_start <= m.end() <= line_end + 1) or (line_start <= m.start() <= line_end):
            desc = re.sub(r"\s+", " ", m.group(1)).strip()
            if not desc:
                return None
            nl = text.find("\n", m.end())
            return desc, (len(text) if nl < 0 else nl + 1)
    return None


def task_comment(text: str) -> str | None:
    """The task ID the file's treewright-task comment names; None without one or when it names a path
    (a file names a task by ID only, never a folder it could climb out with)."""
    t = task_from_text(text)
    return t if t is not None and is_id(t) else None
