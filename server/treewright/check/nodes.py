"""Rules on each node: known names (BT03x), child counts (BT04x), ports (BT1xx), SubTree calls (BT3xx).

One pass over every node of every tree; what needs the whole file (SubTree
cycles, blackboard flow) is collected here and judged in flow.py.
"""
from __future__ import annotations


from lxml import etree

from ..bt import types as BT
from ..bt import version as V
from ..bt.document import EXPLICIT_TAGS
from ..bt.names import allowed_port_name
from ..bt.palette import RESERVED_ATTRS, SCRIPT_ATTRS, NodeModel
from ..bt.text import TextEdit
from ..bt import edits as E
from . import migrate, types
from .context import CheckContext, confident, did_you_mean, suggest
from .diagnostic import Fix, Severity
from .scripts import SCRIPT_PORTS, check_script



class Flow:
    """What the pass collects for the whole-file rules (each element with its document-order index,
    so a finding about it later gets its range without a search)."""

    def __init__(self):
        self.writes: set[str] = set()
        #: reads of keys not written before them: (key, element, attribute, index)
        self.reads: list[tuple[str, object, str, int]] = []
        #: key -> its first use by a port (type, element, attribute, index): BT.CPP creates the entry with
        #: that port's type when it loads the tree
        self.key_types: dict[str, tuple[str | None, object, str, int]] = {}
        #: later uses whose type BT.CPP refuses for that entry: (key, first use, this use)
        self.conflicts: list[tuple[str, tuple, tuple]] = []
        self.calls: list[tuple[str, str, object, int]] = []  # (caller tree, callee ID, element, index)
        #: (tree ID, SubTree name) -> the first SubTree element of that name in that tree (BT305)
        self.subtree_names: dict[tuple[str, str], object] = {}


#: controls that, with one child, have nothing to fall back on (BT047)
_FALLBACKS = frozenset(["Fallback", "ReactiveFallback", "AsyncFallback"])
_UNTYPED = (None, "string", "any")


def check_nodes(ctx: CheckContext) -> Flow:
    """The per-node rules. Written for speed (a 100,000-node file is checked at a few times the cost of
    lxml's parse): the common case, a node of the palette (compact or explicit form) whose attributes
    are declared ports or plain reserved ones (name, ...), runs inline from a plan made once per
    (tag, attribute names[, ID]); every other node goes through _node, the general path."""
    flow = Flow()
    v3 = ctx.doc.effective_format == "3"
    parsed = ctx.parsed
    hint = parsed.hint
    # comments and PIs count in len(element): how many each element holds (the dict keeps those
    # elements alive, so the walk meets the same Python objects)
    misc: dict = {}
    if parsed.has_misc_nodes:
        for c in ctx.doc.root.iter(etree.Comment, etree.ProcessingInstruction):
            p = c.getparent()
            misc[p] = misc.get(p, 0) + 1
    plans = ctx.plans
    judge = types.judge
    blackboard_key = types.blackboard_key
    conflict = BT.connection_conflict
    writes, reads, key_types = flow.writes, flow.reads, flow.key_types
    keymemo: dict[str, str | None] = {}
    reactive = V.has(ctx.palette.version, "reactive_async_children")
    index = 1  # document order of elements (the root is 0): tells positions where each node is
    for child in ctx.doc.root:
        if not isinstance(child.tag, str):
            continue
        if child.tag != "BehaviorTree":
            index += sum(1 for _ in child.iter(etree.Element))
            continue
        tree = child
        tree_id = tree.get("ID") or ""
        it = tree.iter(etree.Element)
        next(it)  # the BehaviorTree itself
        first = index + 1
        index = first - 1  # so that an empty tree moves on by one
        for index, el in enumerate(it, first):
            tag = el.tag
            keys = tuple(el.keys())
            pk = (tag, keys, el.get("ID")) if tag in EXPLICIT_TAGS else (tag, keys)
            plan = plans.get(pk)
            if plan is None:
                plan = plans[pk] = _fast_plan(ctx, pk)
            if plan is False:
                hint(el, index)
                _node(ctx, el, index, tree_id, flow, v3, misc)
                continue
            ntype, model, lo, hi, checks = plan
            # -- children --------------------------------------------------
            n = len(el)
            if hi != 0 or n:
                if misc:
                    n -= misc.get(el, 0)
                if n < lo or (hi is not None and n > hi) or (n == 1 and ntype in _FALLBACKS):
                    hint(el, index)
                    _children(ctx, el, ntype, model, n)
                if ntype == "ReactiveSequence" and model.builtin and reactive:
                    hint(el, index)
                    _reactive_children(ctx, el)
            # -- ports -----------------------------------------------------
            if checks:
                values = el.values()
                for i, name, port, fine, output, w, r, typed in checks:
                    v = values[i]
                    if "{" in v or "}" in v:
                        key = keymemo.get(v, "")
                        if key == "":
                            key = keymemo[v] = blackboard_key(v)
                        if key is None:  # malformed, or a literal with braces
                            hint(el, index)
                            _value(ctx, el, ntype, port, name, v, flow, index)
                            continue
                        if key == "=":
                            key = name
                        if w:
                            writes.add(key)
                        if r and key not in writes:  # a read is judged at the end, unless already written
                            reads.append((key, el, name, index))
                        kt = key_types.get(key)
                        if kt is None:
                            key_types[key] = (port.entry_type, el, name, index, port.direction)
                        elif conflict(kt[0], port.entry_type):
                            flow.conflicts.append((key, kt, (port.entry_type, el, name, index, port.direction)))
                    elif output:
                        if v:
                            hint(el, index)
                            _literal_output(ctx, el, ntype, port, name, v)
                    elif typed and judge(fine, v)[0] != "ok":
                        hint(el, index)
                        _bad_literal(ctx, el, ntype, port, name, v, fine)
        index += 1
    return flow


def _fast_plan(ctx: CheckContext, pk: tuple):
    """For (tag, attribute names[, ID]): (node type, model, min children, max children, port checks) when
    check_nodes may judge such nodes inline, else False (they need _node)."""
    tag, keys = pk[0], pk[1]
    ntype = pk[2] if len(pk) == 3 else tag
    if ntype is None or tag == "SubTree":
        return False
    model = ctx.palette.nodes.get(ntype)
    if model is None or model.category == "SubTree":
        return False
    if tag != ntype and model.category != tag and not model.builtin:  # BT033
        return False
    checks = _plan(model, ntype, keys)
    if checks is None:
        return False
    return ntype, model, model.children[0], model.children[1], checks


def _node(ctx: CheckContext, el, index: int, tree_id: str, flow: Flow, v3: bool, misc: dict) -> None:
    """Every rule on one node, in the general case (explicit form, unknown names, SubTree calls,
    undeclared or reserved attributes, missing ports, nodes with special rules)."""
    tag = el.tag
    palette = ctx.palette.nodes
    # -- what is this node? ----------------------------------------------
    if tag in EXPLICIT_TAGS and tag != "SubTree":
        ntype = el.get("ID")
        if ntype is None:
            ctx.report(
                "BT031",
                Severity.ERROR,
                f'<{tag}> without ID: the explicit form needs ID="NodeName" (or write the compact form <NodeName .../>).',
                ctx.name_span(el),
            )
            return
        model = palette.get(ntype)
        if model is not None and model.category != tag and not model.builtin:
            ctx.report(
                "BT033",
                Severity.WARNING,
                f"{ntype} is registered as {model.category}, but written as <{tag}>: use <{model.category} ID=\"{ntype}\"> or <{ntype}/>.",
                ctx.name_span(el),
                [Fix(f"Write <{model.category}>", E.rename_tag(ctx.parsed, el, model.category), True, "rename")],
            )
    else:
        ntype = tag
        model = palette.get(ntype)
    if model is None:
        if tag == "SubTreePlus" and v3:
            model = palette.get("SubTreePlus")
        else:
            _unknown(ctx, el, ntype, tag, ctx.doc.trees, v3)
            return
    # -- children ----------------------------------------------------------
    n = len(el)
    if model.children[1] != 0 or n:
        _children(ctx, el, ntype, model, n - misc.get(el, 0))
    if ntype == "ReactiveSequence" and model.builtin and V.has(ctx.palette.version, "reactive_async_children"):
        _reactive_children(ctx, el)
    # -- SubTree calls, or ports -------------------------------------------
    if model.category == "SubTree" and ntype in ("SubTree", "SubTreePlus"):
        _subtree_call(ctx, el, tree_id, flow, v3, index)
    else:
        _ports_slow(ctx, el, ntype, model, flow, v3, index)


def _unknown(ctx: CheckContext, el, ntype: str, tag: str, trees, v3: bool) -> None:
    parsed = ctx.parsed
    span = ctx.attr_value_span(el, "ID") if tag in EXPLICIT_TAGS else ctx.name_span(el)
    fixes: list[Fix] = []
    v4name = migrate.MISSPELLINGS.get(ntype)
    if ntype in migrate.BLACKBOARD_CHECKS and not v3 and tag not in EXPLICIT_TAGS:
        ctx.report(
            "BT032",
            Severity.ERROR,
            f"{ntype} is a BehaviorTree.CPP 3 node that version 4 removed: use <Precondition if=\"key == value\"> instead.",
            span,
            [Fix("Rewrite as <Precondition>", migrate.blackboard_check_edits(parsed, el), True, "migrate")],
        )
        return
    if v4name and v4name in ctx.palette.nodes:
        old = ntype in migrate.V3_RENAMES
        exact = ntype not in migrate.APPROXIMATE
        if not exact:
            msg = f"{ntype} (a node with memory) was removed from BehaviorTree.CPP; {v4name} is the closest node, but {migrate.APPROXIMATE[ntype]}."
        elif old:
            msg = f"{ntype} is the BehaviorTree.CPP 3 name; version 4 calls it {v4name}."
        else:
            msg = f"{ntype} is not a BehaviorTree.CPP node; you probably mean {v4name}."
        ctx.report("BT032", Severity.ERROR, msg, span,
                   [Fix(f"Rename to {v4name}", migrate.rename_node_edits(parsed, el, v4name), exact, "rename")])
        return
    if ntype in trees and tag not in EXPLICIT_TAGS:
        p = parsed.pos(el)
        ctx.report(
            "BT034",
            Severity.ERROR,
            f'{ntype} is a <BehaviorTree> of this file: call it as <SubTree ID="{ntype}"/>.',
            span,
            [Fix(f'Call it as <SubTree ID="{ntype}">', [TextEdit(p.name_span.start, p.name_span.end, f'SubTree ID="{ntype}"')]
                 + ([TextEdit(p.end_tag.start + 2, p.end_tag.start + 2 + len(p.name), "SubTree")] if p.end_tag else []), True, "rename")],
        )
        return
    opts = ctx.suggest(ntype, ctx.palette.nodes)
    for o in opts:
        fixes.append(Fix(f"Rename to {o}", migrate.rename_node_edits(parsed, el, o), ctx.confident(ntype, o), "rename"))
    fixes.append(Fix(f"Remove <{ntype}>", [E.remove_element(parsed, el)], False, "remove"))
    where = f"BehaviorTree.CPP {ctx.doc.effective_format}"
    n_user = len(ctx.palette.user)
    ctx.report(
        "BT030",
        Severity.ERROR,
        f"Node not recognized: {ntype or '(empty ID)'}. It is neither a built-in of {where} nor in the palette"
        f" ({n_user} node{'s' if n_user != 1 else ''} loaded).{did_you_mean(opts)}"
        + ("" if opts else " Add its model to a palette file (TreeNodesModel) or remove it."),
        span,
        fixes,
    )


#: BT.CPP's VerifyXML counts these children of a ReactiveSequence as asynchronous (of them, only
#: AsyncSequence is a registered control node)
_ASYNC_CONTROLS = frozenset(["ThreadedAction", "StatefulActionNode", "CoroActionNode", "AsyncSequence"])


def _reactive_children(ctx: CheckContext, el) -> None:
    """BT.CPP 4.7+ VerifyXML on a ReactiveSequence: each child is looked up by its tag, so an explicit
    <Action ID="X"> child is "Unknown node type: Action"; more than one async child is refused."""
    nodes = ctx.palette.nodes
    asyncs = 0
    ver = V.label(ctx.palette.version)
    for c in el:
        if not isinstance(c.tag, str):
            continue
        if c.tag in EXPLICIT_TAGS and c.tag != "SubTree" and c.tag not in nodes:
            cid = c.get("ID")
            fixes = []
            if cid:
                fixes.append(Fix(f"Write <{cid}>", E.rename_tag(ctx.parsed, c, cid) + [E.remove_attr(ctx.parsed, c, "ID")], True, "rename"))
            ctx.report(
                "BT044",
                Severity.ERROR,
                f"BehaviorTree.CPP {ver} refuses a child of a ReactiveSequence written <{c.tag} ID=...> "
                f"(\"Unknown node type: {c.tag}\"): it looks each child up by its tag. Write it in the compact form"
                + (f" <{cid}/>." if cid else "."),
                ctx.name_span(c),
                fixes,
            )
            continue
        m = nodes.get(c.tag)
        if m is not None and m.category == "Control" and c.tag in _ASYNC_CONTROLS:
            asyncs += 1
            if asyncs == 2:
                ctx.report(
                    "BT044",
                    Severity.ERROR,
                    "A ReactiveSequence cannot have more than one async child (BehaviorTree.CPP "
                    f"{ver}): it would restart the first while the second runs. Use a SequenceWithMemory or "
                    "a Sequence for these children, or keep one AsyncSequence.",
                    ctx.name_span(c),
                    [Fix("Make it a Sequence", E.rename_tag(ctx.parsed, c, "Sequence"), False, "rename")],
                )


def _children(ctx: CheckContext, el, ntype: str, model: NodeModel, n: int) -> None:
    lo, hi = model.children
    if lo <= n and (hi is None or n <= hi):
        if model.category == "Control" and n == 1 and ntype in _FALLBACKS:
            ctx.report(
                "BT047",
                Severity.HINT,
                f"This {ntype} has a single child, so it has no alternative to fall back on: it behaves like the child alone.",
                ctx.name_span(el),
                [Fix(f"Replace the {ntype} by its child", E.unwrap_element(ctx.parsed, el), True, "unwrap")],
            )
        return
    cat = model.category
    span = ctx.name_span(el)
    if cat == "Decorator":
        fixes = []
        if n == 0:
            fixes.append(Fix(f"Remove the empty {ntype}", [E.remove_element(ctx.parsed, el)], False, "remove"))
        ctx.report(
            "BT040",
            Severity.ERROR,
            f"The decorator {ntype} must have exactly 1 child (it has {n})"
            + (": wrap the children in a <Sequence>." if n > 1 else ": add the node it decorates."),
            span,
            fixes,
        )
    elif cat == "Control" and n == 0 and lo == 1:
        ctx.report(
            "BT041",
            Severity.ERROR,
            f"The control node {ntype} has no children: add children or remove it.",
            span,
            [Fix(f"Remove the empty {ntype}", [E.remove_element(ctx.parsed, el)], False, "remove")],
        )
    elif cat in ("Action", "Condition", "SubTree"):
        what = "A SubTree" if cat == "SubTree" else f"The {cat.lower()} {ntype}"
        ctx.report(
            "BT302" if cat == "SubTree" else "BT042",
            Severity.ERROR,
            f"{what} cannot have children (it has {n}): move them into a control node such as <Sequence>.",
            span,
        )
    else:
        rng = f"exactly {lo}" if lo == hi else f"{lo} or more" if hi is None else f"{lo} to {hi}"
        extra = ""
        if ntype.startswith("Switch"):
            extra = f" (one per case and a default as the last)"
        elif ntype in ("IfThenElse", "WhileDoElse"):
            extra = " (condition, then-branch, optional else-branch)"
        elif ntype == "TryCatch":
            extra = " (the try children and a last catch child)"
        ctx.report("BT043", Severity.ERROR, f"{ntype} needs {rng} children{extra}; it has {n}.", span)


#: nodes whose ports get rules beyond one value at a time
_SPECIAL = frozenset(["Parallel", "ParallelAll", "SetBlackboard", *SCRIPT_PORTS])


def _plan(model: NodeModel, ntype: str, keys: tuple) -> list | None:
    """For a node type and its attribute names: None when the slow path must run (an undeclared or
    reserved attribute, a required port missing, a special node), else the (index, name, port, kind)
    of each attribute whose value needs a look."""
    if ntype in _SPECIAL:
        return None
    ports = model.ports
    checks = []
    for i, name in enumerate(keys):
        if name in RESERVED_ATTRS or not allowed_port_name(name):  # name, ID, _description...: not ports
            if name in SCRIPT_ATTRS or name[:1] == "_" and name not in RESERVED_ATTRS:
                return None  # scripts, and the slow path's look at unknown '_' attributes
            continue
        port = ports.get(name)
        if port is None:
            return None
        fine = types.fine_kind(port.type)
        checks.append((i, name, port, fine, port.direction == "output", port.writes,
                       port.reads and port.direction == "input", types.converts_text(fine)))
    for pname, _port in _required(model):
        if pname not in keys:
            return None
    return checks


#: attributes of one element whose ports are checked; lxml reads the values of an element in time
#: quadratic in their number (20,000 take a second), so past this the element gets BT006 instead
MAX_ATTRIBUTES = 1000


def _ports_slow(ctx: CheckContext, el, ntype: str, model: NodeModel, flow: Flow, v3: bool, index: int) -> None:
    ports = model.ports
    n_attrs = len(el.keys())  # keys() is linear
    if n_attrs > MAX_ATTRIBUTES:
        ctx.report(
            "BT006",
            Severity.WARNING,
            f"This {ntype} has {n_attrs:,} attributes; Treewright checks the ports of nodes with up to "
            f"{MAX_ATTRIBUTES:,}, so none of these was checked. A node has one attribute per port: "
            "remove the ones its model does not declare.",
            ctx.name_span(el),
        )
        return
    items = el.items()
    attrib = dict(items) if items else {}
    for name, value in items:
        if name in RESERVED_ATTRS:
            if name in SCRIPT_ATTRS:
                flow.writes.update(check_script(ctx, el, name, value, f"{name} condition"))
            continue
        if not allowed_port_name(name):
            _not_a_port(ctx, el, name)
            continue
        port = ports.get(name)
        if port is None:
            _undeclared(ctx, el, ntype, model, name, v3)
            continue
        _value(ctx, el, ntype, port, name, value, flow, index)
    # required ports
    for pname, port in _required(model):
        if pname not in attrib:
            builtin = model.builtin
            sev = Severity.ERROR
            tip = f' (type {port.type})' if port.type else ""
            ctx.report(
                "BT101",
                sev,
                f"{ntype} needs a value for port {pname}{tip}, which has no default"
                + (": BehaviorTree.CPP fails when the node is ticked." if builtin else ": its palette marks it required.")
                + f' Add {pname}="..." or a blackboard key {pname}="{{{pname}}}".',
                ctx.name_span(el),
                [Fix(f'Add {pname}=""', [E.insert_attr(ctx.parsed, el, pname, "")], False, "insert")],
            )
    if ntype == "Parallel" or ntype == "ParallelAll":
        _parallel(ctx, el, ntype)
    for sp in SCRIPT_PORTS.get(ntype, ()):
        if sp in attrib and model.builtin:
            flow.writes.update(check_script(ctx, el, sp, attrib[sp], f"{ntype} {sp}"))
    if ntype == "SetBlackboard":
        out = attrib.get("output_key")
        if out:
            flow.writes.add(types.blackboard_key(out) or out)


_REQUIRED: dict[int, list] = {}


def _required(model: NodeModel) -> list:
    key = id(model.ports)
    hit = _REQUIRED.get(key)
    if hit is None or hit[0] is not model.ports:
        hit = _REQUIRED[key] = (model.ports, [(n, p) for n, p in model.ports.items() if p.required])
        if len(_REQUIRED) > 10000:
            _REQUIRED.clear()
    return hit[1]


def _undeclared(ctx: CheckContext, el, ntype: str, model: NodeModel, name: str, v3: bool) -> None:
    parsed = ctx.parsed
    if not v3 and ntype == "Parallel" and name in migrate.PARALLEL_PORTS:
        new = migrate.PARALLEL_PORTS[name]
        ctx.report(
            "BT110",
            Severity.ERROR,
            f"Parallel has no port {name}"
            + (" (the BehaviorTree.CPP 3 name)" if name != "threshold" else "")
            + f": version 4 calls it {new}.",
            ctx.attr_name_span(el, name),
            [Fix(f"Rename to {new}", [E.rename_attr(parsed, el, name, new)], el.get(new) is None, "rename")],
        )
        return
    opts = ctx.suggest(name, model.ports)
    fixes = [Fix(f"Rename to {o}", [E.rename_attr(parsed, el, name, o)], ctx.confident(name, o) and el.get(o) is None, "rename") for o in opts]
    fixes.append(Fix(f"Remove {name}", [E.remove_attr(parsed, el, name)], False, "remove"))
    declared = ", ".join(model.ports) or "none"
    ctx.report(
        "BT100",
        Severity.ERROR,
        f"{ntype} has no port named {name} (its ports: {declared}): BehaviorTree.CPP refuses a port that the node's model does not provide."
        + did_you_mean(opts)
        + ("" if opts else f" Remove it, or declare it in {ntype}'s model."),
        ctx.attr_name_span(el, name),
        fixes,
    )


def _value(ctx: CheckContext, el, ntype: str, port, name: str, value: str, flow: Flow, index: int) -> None:
    """One port value, judged as BT.CPP 4.10 does: at load, a value that is not '{...}' (3 characters or
    more, no trimming) is a literal, converted right away when the port is strongly typed; when the node
    runs, getRemappedKey trims spaces and reads '{key}' as an entry."""
    fine = types.fine_kind(port.type)
    if "{" not in value and "}" not in value:  # the common case: a literal
        if port.direction == "output":
            if value:
                _literal_output(ctx, el, ntype, port, name, value)
            return
        if types.converts_text(fine) and types.judge(fine, value)[0] != "ok":
            _bad_literal(ctx, el, ntype, port, name, value, fine)
        return
    key = types.runtime_key(value)
    at_load = types.load_pointer(value) or value == "{=}"
    span = ctx.attr_value_span(el, name)
    if key is not None and not at_load:
        # '{key} ' or ' {key}': BT.CPP trims them when the node runs, but converts the text at load
        trimmed = value.strip(" ")
        fix = [Fix("Remove the blanks around the braces", [E.set_attr_value(ctx.parsed, el, name, trimmed)], True, "format")]
        if types.converts_text(fine):
            ctx.report("BT103", Severity.ERROR,
                       f"The value {value!r} of port {name} has blanks around its braces: BehaviorTree.CPP reads a "
                       f"blackboard key at load only when the value starts with '{{' and ends with '}}', so it converts "
                       f"the text to {port.type} and fails (\"can not be converted to {port.type}\"). Write {trimmed}.",
                       span, fix)
            return
        ctx.report("BT103", Severity.HINT,
                   f"The value {value!r} of port {name} has blanks around its braces; BehaviorTree.CPP trims them and "
                   f"reads the entry {{{key}}}, but tools that do not trim will not: write {trimmed}.", span, fix)
    if key is not None and key not in ("", "@"):
        inner = key
        if inner != inner.strip() or "{" in inner or "}" in inner:
            clean = inner.strip()
            fixes = []
            if clean and not any(c.isspace() or c in "{}" for c in clean):
                fixes.append(Fix("Remove the blanks", [E.set_attr_value(ctx.parsed, el, name, "{" + clean + "}")], True, "edit"))
            what = "has blanks inside the braces" if inner != inner.strip() else "has nested braces"
            ctx.report("BT103", Severity.WARNING,
                       f"The key of {value!r} (port {name}) {what}: BehaviorTree.CPP takes the entry named {inner!r} as "
                       f"it is, a different entry from {clean!r}." + (f" Write {{{clean}}}." if fixes else ""), span, fixes)
        if key == "=":
            key = name
        _use_key(flow, key, port, el, name, index)
        return
    # a literal with braces: '{}', '{key', 'key}', '{@}', 'json:{...}'
    if types.converts_text(fine) and types.judge(fine, value)[0] != "bad":
        if port.direction != "output":  # BT.CPP converts it, as any literal (a JSON text, say)
            return
    bad = types.malformed_key(value) or "is not a blackboard key"
    fixes = []
    v = value.strip()
    if v.startswith("{") and not v.endswith("}") and "}" not in v and len(v) > 1:
        fixes.append(Fix("Add the closing '}'", [E.set_attr_value(ctx.parsed, el, name, v + "}")], True, "edit"))
    elif v.endswith("}") and not v.startswith("{") and "{" not in v and len(v) > 1:
        fixes.append(Fix("Add the opening '{'", [E.set_attr_value(ctx.parsed, el, name, "{" + v)], True, "edit"))
    if types.converts_text(fine):
        why = (f"BehaviorTree.CPP takes it as a literal and cannot convert it to {port.type} "
               f"(\"can not be converted to {port.type}\")")
        sev = Severity.ERROR
    elif port.direction == "output":
        why = "an output port needs a blackboard entry to write to"
        sev = Severity.ERROR if value.startswith("{") else Severity.WARNING
    else:
        why = f"BehaviorTree.CPP passes the text {value!r} itself to the node"
        sev = Severity.WARNING
    ctx.report("BT103", sev, f"The value {value!r} of port {name} {bad}: {why}. A blackboard key is written {{key}}.",
               span, fixes)


def _use_key(flow: Flow, key: str, port, el, name: str, index: int) -> None:
    if port.writes:
        flow.writes.add(key)
    if port.reads and port.direction == "input" and key not in flow.writes:
        flow.reads.append((key, el, name, index))
    kt = flow.key_types.get(key)
    if kt is None:
        flow.key_types[key] = (port.entry_type, el, name, index, port.direction)
    elif BT.connection_conflict(kt[0], port.entry_type):
        flow.conflicts.append((key, kt, (port.entry_type, el, name, index, port.direction)))


def _literal_output(ctx: CheckContext, el, ntype: str, port, name: str, value: str) -> None:
    fine = types.fine_kind(port.type)
    if types.converts_text(fine) and types.judge(fine, value)[0] == "bad":
        _bad_literal(ctx, el, ntype, port, name, value, fine)
        return
    ctx.report(
        "BT106",
        Severity.WARNING,
        f"Output port {name} of {ntype} is given the literal {value!r}: an output must name a blackboard entry, e.g. {name}=\"{{{value}}}\".",
        ctx.attr_value_span(el, name),
        [Fix(f"Write {{{value}}}", [E.set_attr_value(ctx.parsed, el, name, "{" + value + "}")], False, "edit")],
    )


def _bad_literal(ctx: CheckContext, el, ntype: str, port, name: str, value: str, fine: str) -> None:
    verdict, what = types.judge(fine, value)
    span = ctx.attr_value_span(el, name)
    if verdict == "partial":
        used = value[: len(value) - len(what.rest)]
        ctx.report(
            "BT102",
            Severity.WARNING,
            f"BehaviorTree.CPP reads {value!r} as {used} for port {name} ({port.type}) of {ntype}: "
            f"convertFromString stops at {what.rest[:1]!r} and ignores {what.rest!r}. Write {used}"
            + (" or use a double port." if fine in BT.INTEGER and what.rest[:1] in ".eE" else "."),
            span,
            [Fix(f"Write {used}", [E.set_attr_value(ctx.parsed, el, name, used)], True, "edit")],
        )
        return
    fixes = []
    stripped = value.strip()
    if stripped != value and types.judge(fine, stripped)[0] == "ok":
        fixes.append(Fix(f"Write {stripped}", [E.set_attr_value(ctx.parsed, el, name, stripped)], True, "edit"))
    elif value.startswith("+") and types.judge(fine, value[1:])[0] == "ok":
        fixes.append(Fix(f"Write {value[1:]}", [E.set_attr_value(ctx.parsed, el, name, value[1:])], True, "edit"))
    elif fine == "pointer":  # no text makes a pointer: use the port's default, or an entry
        fixes.append(Fix(f"Remove {name} (use the port's default)", [E.remove_attr(ctx.parsed, el, name)], not value, "remove"))
        fixes.append(Fix(f"Write {{{name}}}", [E.set_attr_value(ctx.parsed, el, name, "{" + name + "}")], False, "edit"))
    ctx.report(
        "BT102",
        Severity.ERROR,
        f"The port with name \"{name}\" and value \"{value}\" can not be converted to {port.type} ({what}): "
        f"{ntype} needs {BT.EXAMPLES.get(fine, 'a value of that type')} there"
        + (" (no sign '+', no blanks)" if fine in BT.NUMERIC else "") + f", or a blackboard key like {{{name}}}.",
        span,
        fixes,
    )


def _not_a_port(ctx: CheckContext, el, name: str) -> None:
    """An attribute BT.CPP keeps as an 'other attribute' (it starts with '_', say): no port, no error; one
    that looks like a mistyped pre/postcondition gets a warning, as BT.CPP would ignore the script."""
    if not name.startswith("_"):
        return
    opts = [o for o in suggest(name, SCRIPT_ATTRS | {"_autoremap"}) if ctx.confident(name, o)]
    if opts:
        o = opts[0]
        ctx.report(
            "BT100",
            Severity.WARNING,
            f"{name} is not a condition BehaviorTree.CPP knows, so it keeps it as a plain attribute and never runs it. "
            f"Did you mean {o}?",
            ctx.attr_name_span(el, name),
            [Fix(f"Rename to {o}", [E.rename_attr(ctx.parsed, el, name, o)], el.get(o) is None, "rename")],
        )


def _int(v):
    try:
        return int(v)
    except (TypeError, ValueError):
        return None


def _parallel(ctx: CheckContext, el, ntype: str) -> None:
    n = sum(1 for c in el if isinstance(c.tag, str))
    if n == 0:
        return
    if ntype == "Parallel":
        checks = [("success_count", -1, "succeed"), ("failure_count", 1, "fail")]
    else:
        checks = [("max_failures", 1, "fail")]
    for port, default, verb in checks:
        raw = el.get(port)
        v = _int(raw) if raw is not None else default
        if v is None:
            continue
        eff = n + v + 1 if v < 0 else v
        if eff > n or eff < 0:
            ctx.report(
                "BT046",
                Severity.ERROR,
                f"{ntype} has {n} children, so {port}={v} can never be reached: it can never {verb} "
                f"(BehaviorTree.CPP throws when ticked). Use a value from 1 to {n}, or a negative one counting from the total.",
                ctx.attr_value_span(el, port) if raw is not None else ctx.name_span(el),
            )


def _free_name(base: str, taken: set) -> str:
    i = 2
    while f"{base}_{i}" in taken:
        i += 1
    return f"{base}_{i}"


def _subtree_call(ctx: CheckContext, el, tree_id: str, flow: Flow, v3: bool, index: int) -> None:
    sid = el.get("ID")
    if sid is None:
        ctx.report("BT031", Severity.ERROR, '<SubTree> without ID: add ID="TreeName", the ID of the <BehaviorTree> to run.', ctx.name_span(el))
        return
    flow.calls.append((tree_id, sid, el, index))
    inst = el.get("name")
    if inst is not None and V.has(ctx.palette.version, "duplicate_subtree_path"):
        first = flow.subtree_names.setdefault((tree_id, inst), el)
        if first is not el:
            new = _free_name(inst, {n for (t, n) in flow.subtree_names if t == tree_id})
            ctx.report(
                "BT305",
                Severity.ERROR,
                f"Duplicate SubTree path detected: '{inst}' (BehaviorTree.CPP {V.label(ctx.palette.version)}): "
                f"the SubTree at line {ctx.line_of(first)} in this tree already has name=\"{inst}\". "
                "Use unique names, or omit the name so that BehaviorTree.CPP makes a unique path.",
                ctx.attr_value_span(el, "name"),
                [Fix(f'Rename to "{new}"', [E.set_attr_value(ctx.parsed, el, "name", new)], True, "rename"),
                 Fix("Remove the name", [E.remove_attr(ctx.parsed, el, "name")], False, "remove")],
            )
    trees = ctx.doc.trees
    if not ctx.doc.knows_tree(sid):
        unresolved = any(problem for _el, _full, problem in ctx.doc.includes)
        opts = suggest(sid, list(trees) + list(ctx.doc.included_trees) + list(ctx.doc.project_trees))
        ctx.report(
            "BT300",
            Severity.WARNING if unresolved else Severity.ERROR,
            f"Can't find a tree with name: {sid}. No <BehaviorTree ID=\"{sid}\"> in this file"
            + (" or the files it includes" if ctx.doc.includes else "")
            + (f" or the {len(ctx.doc.project.files)} other files of the project" if ctx.doc.project is not None else "")
            + (" (an <include> could not be read, so it may be there)" if unresolved else "")
            + "." + did_you_mean(opts),
            ctx.attr_value_span(el, "ID"),
            [Fix(f"Call {o}", [E.set_attr_value(ctx.parsed, el, "ID", o)], confident(sid, o), "rename") for o in opts],
        )
    n_attrs = len(el.keys())
    if n_attrs > MAX_ATTRIBUTES:
        ctx.report(
            "BT006",
            Severity.WARNING,
            f"This SubTree call has {n_attrs:,} attributes; Treewright checks calls with up to {MAX_ATTRIBUTES:,}, "
            "so its remappings were not checked.",
            ctx.name_span(el),
        )
        return
    autoremap = el.get("_autoremap", "false").lower() == "true" or el.get("__shared_blackboard", "false").lower() == "true" or el.get("__autoremap", "false").lower() == "true"
    for k, v in el.attrib.items():
        if k in ("ID", "name") or k.startswith("_"):
            if not v3 and k in migrate.SUBTREE_PORTS:
                ctx.report(
                    "BT110",
                    Severity.ERROR,
                    f"{k} is the BehaviorTree.CPP 3 spelling: version 4 writes _autoremap.",
                    ctx.attr_name_span(el, k),
                    [Fix("Rename to _autoremap", [E.rename_attr(ctx.parsed, el, k, "_autoremap")], el.get("_autoremap") is None, "rename")],
                )
            continue
        bad = types.malformed_key(v)
        if bad and v.startswith("{"):
            ctx.report("BT103", Severity.WARNING,
                       f"The remapping {k}={v!r} {bad}: BehaviorTree.CPP passes the text itself to the SubTree's port. "
                       "A blackboard key is written {key}.", ctx.attr_value_span(el, k))
            continue
        key = types.blackboard_key(v)
        if key == "=":
            key = k
        if key is not None:
            flow.writes.add(key)  # the subtree may write it; its reads are judged inside the subtree
        elif v3 and el.tag == "SubTree":
            flow.writes.add(v)
        flow.writes.add(k)
    model = ctx.doc.subtree_models.get(sid)
    if model and not autoremap:
        for pname, port in model.ports.items():
            if port.default is None and pname not in el.attrib:
                ctx.report(
                    "BT303",
                    Severity.ERROR,
                    f"The SubTree {sid} declares port {pname} without a default, and this call does not remap it: "
                    f'add {pname}="{{{pname}}}" (or _autoremap="true").',
                    ctx.name_span(el),
                    [Fix(f'Add {pname}="{{{pname}}}"', [E.insert_attr(ctx.parsed, el, pname, "{" + pname + "}")], False, "insert")],
                )
