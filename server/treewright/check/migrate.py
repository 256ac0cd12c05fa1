"""BehaviorTree.CPP 3 -> 4 migration and the v3 names and misspellings seen in v4 files.

Does more than BT.CPP's own convert_v3_to_v4.py: Parallel threshold ports,
BlackboardCheck* (rewritten as Precondition scripts), explicit-form names such
as <Control ID="SequenceStar">, SubTree remaps wrapped in {} and
__shared_blackboard / __autoremap.
"""
from __future__ import annotations

import re

from ..bt.document import EXPLICIT_TAGS, node_type
from ..bt.text import TextEdit
from ..bt import edits as E

#: v3 node names and their v4 names
V3_RENAMES = {
    "SequenceStar": "SequenceWithMemory",
    "SubTreePlus": "SubTree",
    "RetryUntilSuccesful": "RetryUntilSuccessful",
    "FallbackStar": "Fallback",
}
#: names people (and models) write that mean a v4 built-in
MISSPELLINGS = {
    "RetryUntilSuccesful": "RetryUntilSuccessful",
    "RetryUntilSuccess": "RetryUntilSuccessful",
    "RepeatUntilSuccess": "RetryUntilSuccessful",
    "RepeatUntilSuccessful": "RetryUntilSuccessful",
    "Retry": "RetryUntilSuccessful",
    "Selector": "Fallback",
    "ReactiveSelector": "ReactiveFallback",
    "Negation": "Inverter",
    "Invert": "Inverter",
    "Not": "Inverter",
    "SequenceStar": "SequenceWithMemory",
    "FallbackStar": "Fallback",
    "SubTreePlus": "SubTree",
}
#: renames whose behaviour differs: not applied by fix-all; the reason is shown
APPROXIMATE = {
    "FallbackStar": "FallbackStar remembered its position across restarts and Fallback does not: check the tree's behaviour",
}
BLACKBOARD_CHECKS = {"BlackboardCheckInt": "int", "BlackboardCheckDouble": "double", "BlackboardCheckString": "string", "BlackboardCheckBool": "bool"}
PARALLEL_PORTS = {"success_threshold": "success_count", "failure_threshold": "failure_count", "threshold": "success_count"}
SUBTREE_PORTS = {"__shared_blackboard": "_autoremap", "__autoremap": "_autoremap"}


def rename_node_edits(parsed, el, new: str) -> list[TextEdit]:
    if el.tag in EXPLICIT_TAGS and el.get("ID") is not None and el.tag != "SubTree":
        return [E.set_attr_value(parsed, el, "ID", new)]
    if el.tag == "SubTreePlus":
        return E.rename_tag(parsed, el, "SubTree")
    return E.rename_tag(parsed, el, new)


def _script_value(raw: str, kind: str) -> str:
    m = re.fullmatch(r"\{@?([^{}]+)\}", raw.strip())
    if m:
        return m.group(1).strip()
    if kind in ("int", "double") and re.fullmatch(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", raw.strip()):
        return raw.strip()
    if kind == "bool" and raw.strip().lower() in ("true", "false"):
        return raw.strip().lower()
    return "'" + raw.replace("'", "") + "'"


def blackboard_check_edits(parsed, el) -> list[TextEdit]:
    """<BlackboardCheckInt value_A="{x}" value_B="3" return_on_mismatch="FAILURE"> -> <Precondition if="x == 3" else="FAILURE">."""
    kind = BLACKBOARD_CHECKS[node_type(el)]
    a = _script_value(el.get("value_A", ""), kind)
    b = _script_value(el.get("value_B", ""), kind)
    attrs = [f'if="{E.escape_attr(f"{a} == {b}")}"', f'else="{E.escape_attr(el.get("return_on_mismatch", "FAILURE"))}"']
    for k, v in el.attrib.items():
        if k not in ("value_A", "value_B", "return_on_mismatch", "ID"):
            attrs.append(f'{k}="{E.escape_attr(v)}"')
    p = parsed.pos(el)
    end = p.attrs[-1].span.end if p.attrs else p.name_span.end
    edits = [TextEdit(p.name_span.start, end, "Precondition " + " ".join(attrs))]
    if p.end_tag is not None:
        s = p.end_tag.start + 2
        edits.append(TextEdit(s, s + len(p.name), "Precondition"))
    return edits


def port_rename_edits(parsed, el) -> list[tuple[str, str, TextEdit]]:
    """(old, new, edit) for v3 port names on Parallel and SubTree nodes."""
    t = node_type(el)
    table = PARALLEL_PORTS if t == "Parallel" else SUBTREE_PORTS if el.tag in ("SubTree", "SubTreePlus") else {}
    out = []
    for old, new in table.items():
        if el.get(old) is not None and el.get(new) is None:
            out.append((old, new, E.rename_attr(parsed, el, old, new)))
    return out


def subtree_remap_edits(parsed, el) -> list[TextEdit]:
    """v3 <SubTree> remaps name parent keys without braces; v4 needs {key}."""
    out = []
    if el.tag != "SubTree":
        return out
    for k, v in el.attrib.items():
        if k in ("ID", "name") or k.startswith("_") or not v or v.startswith("{"):
            continue
        a = parsed.attr_pos(el, k)
        raw = parsed.text[a.value_span.start : a.value_span.end]
        out.append(TextEdit(a.value_span.start, a.value_span.end, "{" + raw + "}"))
    return out


def migration_edits(doc) -> list[TextEdit]:
    """All edits that turn a v3 document into a v4 one."""
    parsed = doc.parsed
    edits: list[TextEdit] = []
    root = doc.root
    fmt = parsed.attr_pos(root, "BTCPP_format")
    if fmt is None:
        edits.append(E.insert_attr(parsed, root, "BTCPP_format", "4"))
    else:
        edits.append(E.set_attr_value(parsed, root, "BTCPP_format", "4"))
    for el, _tree in doc.nodes():
        t = node_type(el)
        if t in BLACKBOARD_CHECKS and el.tag not in EXPLICIT_TAGS:
            edits.extend(blackboard_check_edits(parsed, el))
            continue
        if el.tag == "SubTree" and el.get("__shared_blackboard") is None:
            edits.extend(subtree_remap_edits(parsed, el))
        if t in V3_RENAMES and t not in APPROXIMATE:
            edits.extend(rename_node_edits(parsed, el, V3_RENAMES[t]))
        for _old, _new, e in port_rename_edits(parsed, el):
            edits.append(e)
    return edits
