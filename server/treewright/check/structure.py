"""Rules on the file's shape: root element, format, trees, models (BT01x, BT02x)."""
from __future__ import annotations

from ..bt.document import element_children, is_element
from ..bt.text import TextEdit
from ..bt import edits as E
from . import migrate
from .context import CheckContext, confident, did_you_mean, suggest
from .diagnostic import Fix, Severity
from .names import check_name

ROOT_CHILDREN = ("BehaviorTree", "TreeNodesModel", "include")


def check_root(ctx: CheckContext) -> bool:
    """Returns False when the file is not a BT document (no further rules)."""
    doc, root = ctx.doc, ctx.doc.root
    if root.tag != "root":
        fixes = []
        if isinstance(root.tag, str) and root.tag.lower() == "root":
            fixes = [Fix("Rename to <root>", E.rename_tag(ctx.parsed, root, "root"), True, "rename")]
        ctx.report(
            "BT010",
            Severity.ERROR,
            f"The root element must be <root>, not <{root.tag}>: BehaviorTree.CPP reads only <root> files "
            '(write <root BTCPP_format="4"> around your <BehaviorTree> elements).',
            ctx.name_span(root),
            fixes,
        )
        return False
    fmt = root.get("BTCPP_format")
    if fmt is None:
        ev = doc.v3_evidence
        if ev is not None:
            _report_v3(ctx, f"This file has no BTCPP_format and is written for BehaviorTree.CPP 3 ({ev[1]}).")
        else:
            ctx.report(
                "BT011",
                Severity.WARNING,
                'BTCPP_format is missing: BehaviorTree.CPP 4 warns and assumes version 4. Add BTCPP_format="4" to <root>.',
                ctx.name_span(root),
                [Fix('Add BTCPP_format="4"', [E.insert_attr(ctx.parsed, root, "BTCPP_format", "4")], True, "format")],
            )
    elif fmt == "3":
        _report_v3(ctx, 'This file is BTCPP_format="3": BehaviorTree.CPP 4 cannot load version 3 files.')
    elif fmt != "4":
        ctx.report(
            "BT013",
            Severity.ERROR,
            f'BTCPP_format="{fmt}" is not a format BehaviorTree.CPP knows: use "4" (or "3" for old files).',
            ctx.attr_value_span(root, "BTCPP_format"),
            [Fix('Set BTCPP_format="4"', [E.set_attr_value(ctx.parsed, root, "BTCPP_format", "4")], True, "format")],
        )

    models = [c for c in root if is_element(c) and c.tag == "TreeNodesModel"]
    for extra in models[1:]:
        ctx.report(
            "BT016",
            Severity.ERROR,
            "Only one <TreeNodesModel> is allowed in a file: move these models into the first one.",
            ctx.name_span(extra),
        )
    for c in root:
        if is_element(c) and c.tag not in ROOT_CHILDREN:
            opts = suggest(c.tag, ROOT_CHILDREN)
            fixes = [Fix(f"Rename to <{o}>", E.rename_tag(ctx.parsed, c, o), confident(c.tag, o), "rename") for o in opts]
            ctx.report(
                "BT017",
                Severity.WARNING,
                f"<{c.tag}> is not expected under <root> (only BehaviorTree, TreeNodesModel, include); "
                f"BehaviorTree.CPP ignores it.{did_you_mean(opts)}",
                ctx.name_span(c),
                fixes,
            )
    for el, _full, problem in doc.includes:
        if problem:
            ctx.report("BT018", Severity.WARNING, f"This <include> was not read: {problem}. Trees it defines are not checked.",
                       ctx.attr_value_span(el, "path") if el.get("path") else ctx.name_span(el))
    check_trees(ctx)
    return True


def _report_v3(ctx: CheckContext, why: str) -> None:
    ctx.report(
        "BT012",
        Severity.WARNING,
        f"{why} Migrate it to version 4 (quick fix: renames SequenceStar, SubTreePlus, Parallel thresholds, "
        "BlackboardCheck*, __shared_blackboard and sets BTCPP_format=\"4\").",
        ctx.name_span(ctx.doc.root),
        [Fix("Migrate this file to BehaviorTree.CPP 4", migrate.migration_edits(ctx.doc), True, "migrate")],
    )


def check_trees(ctx: CheckContext) -> None:
    doc, root = ctx.doc, ctx.doc.root
    trees = doc.tree_elements
    seen: dict[str, object] = {}
    registered = ctx.palette.nodes
    for t in trees:
        tid = t.get("ID")
        if tid is None:
            sev = Severity.ERROR if len(trees) > 1 else Severity.INFORMATION
            msg = (
                "A <BehaviorTree> needs an ID when the file has several trees: add ID=\"...\"."
                if len(trees) > 1
                else 'This <BehaviorTree> has no ID; BehaviorTree.CPP accepts that for a single tree, but an ID '
                'lets other files and main_tree_to_execute name it: add ID="MainTree".'
            )
            new_id = "MainTree" if "MainTree" not in doc.trees else f"Tree{len(seen) + 1}"
            ctx.report("BT020", sev, msg, ctx.name_span(t), [Fix(f'Add ID="{new_id}"', [E.insert_attr(ctx.parsed, t, "ID", new_id)], len(trees) == 1, "insert")])
        else:
            check_name(ctx, t, "ID", tid, "tree ID")
            if tid in seen:
                ctx.report(
                    "BT021",
                    Severity.ERROR,
                    f'Another <BehaviorTree> already has ID="{tid}" (line {ctx.line_of(seen[tid])}): tree IDs must be unique.',
                    ctx.attr_value_span(t, "ID"),
                )
            else:
                seen[tid] = t
            if tid in registered and registered[tid].category != "SubTree":
                ctx.report(
                    "BT023",
                    Severity.ERROR,
                    f'The tree ID "{tid}" is also the name of a registered {registered[tid].category} node: '
                    "BehaviorTree.CPP refuses it. Rename the tree.",
                    ctx.attr_value_span(t, "ID"),
                )
        kids = element_children(t)
        if len(kids) != 1:
            fixes = []
            if len(kids) > 1:
                fixes = [Fix("Wrap the children in a <Sequence>", _wrap_edits(ctx, kids, "Sequence"), False, "insert")]
            ctx.report(
                "BT022",
                Severity.ERROR,
                f"A <BehaviorTree> must have exactly one child node (it has {len(kids)}): "
                + ("add a root node such as <Sequence>." if not kids else "wrap them in a <Sequence> or <Fallback>."),
                ctx.name_span(t),
                fixes,
            )

    main = root.get("main_tree_to_execute")
    ids = [t.get("ID") for t in trees if t.get("ID")]
    if main is not None:
        if not doc.knows_tree(main):  # BT.CPP runs an included tree (or a tree registered beside) too
            opts = suggest(main, ids)
            ctx.report(
                "BT015",
                Severity.ERROR,
                f'main_tree_to_execute="{main}" names no <BehaviorTree> in this file (trees: {", ".join(ids) or "none"}).'
                + did_you_mean(opts),
                ctx.attr_value_span(root, "main_tree_to_execute"),
                [Fix(f'Set main_tree_to_execute="{o}"', [E.set_attr_value(ctx.parsed, root, "main_tree_to_execute", o)], confident(main, o), "rename") for o in opts],
            )
    elif len(trees) > 1:
        called = {el.get("ID") for el, _t in doc.nodes() if el.tag == "SubTree"}
        top = [i for i in ids if i not in called]
        fixes = [Fix(f'Set main_tree_to_execute="{i}"', [E.insert_attr(ctx.parsed, root, "main_tree_to_execute", i)], len(top) == 1, "format") for i in (top or ids)[:3]]
        if doc.caller_chooses:  # registered beside other files: the program names the tree (createTree("ID"))
            ctx.report(
                "BT014",
                Severity.INFORMATION,
                "The file has several trees and no main_tree_to_execute: fine when your program registers it "
                "and creates a tree by ID (createTree(\"ID\")), as a project does; createTreeFromFile would refuse "
                "it (\"[main_tree_to_execute] was not specified correctly\")."
                + (f" Set it to {top[0]} if that is the tree to run." if len(top) == 1 else ""),
                ctx.name_span(root),
                fixes,
            )
        else:
            ctx.report(
                "BT014",
                Severity.ERROR,
                "[main_tree_to_execute] was not specified correctly: the file has several trees and BehaviorTree.CPP "
                "cannot tell which to run when it loads the file alone (createTreeFromFile). "
                f"Name one on <root>{' (' + top[0] + ' is the only tree no SubTree calls)' if len(top) == 1 else ''}, "
                "or check it in a project (treewright.toml, or the files together) if your program picks the tree by ID.",
                ctx.name_span(root),
                fixes,
            )
    elif len(trees) == 1 and trees[0].get("ID"):
        tid = trees[0].get("ID")
        ctx.report(
            "BT014",
            Severity.HINT,
            f'main_tree_to_execute is not set; with one tree BehaviorTree.CPP runs "{tid}". Setting it keeps that true when trees are added.',
            ctx.name_span(root),
            [Fix(f'Set main_tree_to_execute="{tid}"', [E.insert_attr(ctx.parsed, root, "main_tree_to_execute", tid)], True, "format")],
        )
    elif not trees and not doc.models_elements:
        ctx.report(
            "BT024",
            Severity.WARNING,
            "This file has no <BehaviorTree> and no <TreeNodesModel>: nothing to run.",
            ctx.name_span(root),
        )


def _wrap_edits(ctx, kids, wrapper: str):
    first, last = ctx.parsed.pos(kids[0]), ctx.parsed.pos(kids[-1])
    return [TextEdit(first.start, first.start, f"<{wrapper}>\n"), TextEdit(last.end, last.end, f"\n</{wrapper}>")]
